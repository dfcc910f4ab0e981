#include "tests/analyzers/html_report/report_fixture.h"

#include <gtest/gtest.h>

#include "core/skills/skills_config.h"

namespace skillscope::testing {

const analyzers::html::MatchReport& sample_report() {
  static const analyzers::html::MatchReport report = [] {
    analyzers::LogAnalysisOptions opt;
    opt.skills = skills::SkillsConfig::defaults();
    auto m = analyzers::html::analyse_match(SKILLSCOPE_SAMPLE_LOGS "/match_seed1.log.gz", opt,
                                            "cfg", "test");
    EXPECT_TRUE(m) << (m ? "" : m.error().to_string());
    return m ? m->report : analyzers::html::MatchReport{};
  }();
  return report;
}

std::size_t count_of(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = hay.find(needle); at != std::string::npos; at = hay.find(needle, at + 1)) ++n;
  return n;
}

}  // namespace skillscope::testing
