// The report in a real browser: Debian's chromium, headless, loads the page of a sample log
// without a console error, and its DOM holds every section and one arrow per pass. Skipped
// when chromium is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "analyzers/html_report/html_page.h"
#include "tests/analyzers/html_report/report_fixture.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers::html {
namespace {

using testing::count_of;
using testing::sample_report;

std::string chromium() {
  for (const char* c : {"chromium", "chromium-browser"}) {
    if (testing::run_command(std::string("command -v ") + c + " >/dev/null 2>&1").exit_code == 0)
      return c;
  }
  return {};
}

TEST(BrowserTest, ChromiumLoadsTheSampleReportWithoutConsoleErrorsAndDrawsEveryPass) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "chromium is not installed";
  const MatchReport& r = sample_report();
  testing::TempDir dir;
  const std::string page = dir.file("report.html");
  std::ofstream(page) << match_page(r, {"match_seed1.log.gz", {}});
  // A console message is logged to stderr as "CONSOLE(line)"; a page error as "Uncaught".
  const auto res = testing::run_command(
      "cd " + testing::shell_quote(dir.path()) + " && HOME=" + testing::shell_quote(dir.path()) +
      " timeout 60 " + browser +
      " --headless --disable-gpu --no-sandbox --no-first-run --disable-extensions "
      "--user-data-dir=" +
      testing::shell_quote(dir.file("profile")) +
      " --enable-logging=stderr --v=0 --virtual-time-budget=2000 --dump-dom file://" +
      testing::shell_quote(page));
  ASSERT_EQ(res.exit_code, 0) << res.err;
  EXPECT_EQ(res.err.find("CONSOLE"), std::string::npos) << res.err;
  EXPECT_EQ(res.err.find("Uncaught"), std::string::npos) << res.err;
  const std::string& dom = res.out;
  for (const char* id :
       {"match-header", "table1", "plots", "possession-timeline", "pass-map-yellow",
        "pass-map-blue", "heat-map", "table1-bars", "ept-outcome", "episodes", "passes"})
    EXPECT_NE(dom.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  // The parsed SVG: one pass arrow per pass, in the browser's own serialisation.
  EXPECT_EQ(count_of(dom, "<line class=\"pass "), r.result.passes.size());
  EXPECT_EQ(count_of(dom, "<tr class=\"pass-row\">"), r.result.passes.size());
}

}  // namespace
}  // namespace skillscope::analyzers::html
