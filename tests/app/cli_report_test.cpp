// `skillscope report`, and every export of `stats`, `compare`, `events` and `report` with a
// team name and a log path made of the characters the formats reserve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analyzers/report/escape.h"
#include "tests/support/run_command.h"
#include "tests/support/synthetic_match.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;
using testing::TempDir;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }
const std::string kSample = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// What LaTeX, Markdown, CSV, JSON and HTML reserve, in a team name and a file name.
const std::string kHostileTeam = "R&D %1 $2 #3 _4 {5} ~6 ^7 \\8 |9| \"q\", <b>";
const std::string kHostileFile = "we,ird \"x\" |&%$#_{}~^\\ <i>.log.gz";

// The first field of every CSV record (RFC 4180) after the header.
std::vector<std::string> first_fields(const std::string& csv) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, first = true, line_start = true;
  for (std::size_t i = 0; i < csv.size(); ++i) {
    const char c = csv[i];
    if (quoted) {
      if (c == '"' && i + 1 < csv.size() && csv[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
      continue;
    }
    if (c == '"' && line_start) {
      quoted = true;
    } else if (c == ',' || c == '\n') {
      if (line_start && !first) out.push_back(cur);
      if (c == '\n') first = false;
      line_start = c == '\n';
      cur.clear();
    } else {
      if (line_start) cur += c;
    }
  }
  return out;
}

class HostileNames : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    log_ = dir_->file(kHostileFile);
    testing::SyntheticMatchOptions o;
    o.duration_s = 12;
    o.yellow_name = kHostileTeam;
    ASSERT_TRUE(testing::write_synthetic_match_file(log_, o).ok());
    db_ = dir_->file("h.db");
    auto r = run_command(bin() + " analyze " + shell_quote(log_) + " --db " + shell_quote(db_));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
  static std::string log_, db_;
};
TempDir* HostileNames::dir_ = nullptr;
std::string HostileNames::log_, HostileNames::db_;

TEST_F(HostileNames, StatsJsonParsesAndHoldsTheNameAndPathIntact) {
  auto r = run_command(bin() + " stats --db " + shell_quote(db_) + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j[0]["log"], log_);
  EXPECT_EQ(j[0]["teams"][0]["name"], kHostileTeam);
}

TEST_F(HostileNames, StatsCsvRecordsReadBackToTheLogPath) {
  auto r = run_command(bin() + " stats --db " + shell_quote(db_) + " --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto logs = first_fields(r.out.substr(0, r.out.find("\n\n") + 1));
  ASSERT_FALSE(logs.empty());
  for (const auto& l : logs) EXPECT_EQ(l, log_);
  EXPECT_NE(r.out.find(analyzers::report::csv_cell(kHostileTeam)), std::string::npos);
}

TEST_F(HostileNames, StatsMarkdownAndLatexEscapeTheName) {
  auto md = run_command(bin() + " stats --db " + shell_quote(db_) + " --format md");
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_NE(md.out.find("### " + analyzers::report::markdown_escape(kHostileTeam) + " (yellow)"),
            std::string::npos);
  auto tex = run_command(bin() + " stats --db " + shell_quote(db_) + " --format latex");
  ASSERT_EQ(tex.exit_code, 0) << tex.err;
  EXPECT_NE(tex.out.find(analyzers::report::latex_escape(kHostileTeam) + " --- " +
                         analyzers::report::latex_escape(log_)),
            std::string::npos);
  EXPECT_EQ(tex.out.find("R&D"), std::string::npos);  // no bare &
}

TEST_F(HostileNames, EventsCsvAndJsonHoldTheLogPathIntact) {
  auto csv = run_command(bin() + " events --db " + shell_quote(db_) + " --type passes --csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const auto logs = first_fields(csv.out);
  ASSERT_FALSE(logs.empty());
  for (const auto& l : logs) EXPECT_EQ(l, log_);
  auto json = run_command(bin() + " events --db " + shell_quote(db_) + " --type episodes --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j[0]["log"], log_);
}

TEST_F(HostileNames, CompareJsonAndCsvHoldTheLogPathAndMarkdownAndLatexEscapeIt) {
  const std::string base = bin() + " compare " + shell_quote(log_) +
                           " --variant default --variant " +
                           shell_quote(std::string(SKILLSCOPE_DOCS) + "/variants/kick_only.pbtxt");
  auto json = run_command(base + " --format json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_NE(json.out.find(nlohmann::json(log_).dump()), std::string::npos);
  ASSERT_NO_THROW({
    const auto parsed = nlohmann::json::parse(json.out);
    EXPECT_FALSE(parsed.is_null());
  });
  auto csv = run_command(base + " --format csv");
  EXPECT_NE(csv.out.find(analyzers::report::csv_cell(log_)), std::string::npos);
  auto md = run_command(base + " --format md");
  EXPECT_NE(md.out.find(analyzers::report::markdown_escape(log_)), std::string::npos);
  auto tex = run_command(base + " --format latex");
  EXPECT_NE(tex.out.find(analyzers::report::latex_escape(log_)), std::string::npos);
}

TEST_F(HostileNames, ReportEscapesTheNameAndPathInTheHtml) {
  const std::string out = dir_->file("r.html");
  auto r = run_command(bin() + " report " + shell_quote(log_) + " -o " + shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(out);
  EXPECT_NE(page.find(analyzers::report::html_escape(kHostileTeam)), std::string::npos);
  EXPECT_NE(page.find(analyzers::report::html_escape(log_)), std::string::npos);
  EXPECT_EQ(page.find("<b>"), std::string::npos);
  EXPECT_EQ(page.find("<i>"), std::string::npos);
}

TEST(CliInfo, JsonOfATeamNameThatIsNotUtf8StillParses) {
  TempDir dir;
  testing::SyntheticMatchOptions o;
  o.duration_s = 2;
  o.blue_name = "Bad \xff\xfe Bytes";
  ASSERT_TRUE(testing::write_synthetic_match_file(dir.file("b.log.gz"), o).ok());
  auto r = run_command(bin() + " info " + shell_quote(dir.file("b.log.gz")) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_NO_THROW({
    const auto parsed = nlohmann::json::parse(r.out);
    EXPECT_FALSE(parsed.is_null());
  });
  EXPECT_NE(r.out.find("Bad \xEF\xBF\xBD\xEF\xBF\xBD Bytes"), std::string::npos) << r.out;
}

TEST(CliReport, WritesOneSelfContainedPageForALog) {
  TempDir dir;
  auto r = run_command(bin() + " report " + shell_quote(kSample) + " -o " +
                       shell_quote(dir.file("r.html")) + " --db " + shell_quote(dir.file("r.db")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(dir.file("r.html"));
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("id=\"pass-map-blue\""), std::string::npos);
  // --db stores the run the page shows.
  auto s = run_command(bin() + " stats --db " + shell_quote(dir.file("r.db")) + " --format json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(nlohmann::json::parse(s.out).size(), 1u);
}

TEST(CliReport, AFolderGivesATournamentPageLinkingAPagePerMatch) {
  TempDir dir;
  for (const char* n : {"a.log.gz", "b.log.gz"}) std::filesystem::copy_file(kSample, dir.file(n));
  const std::string out = dir.file("site/index.html");
  std::filesystem::create_directories(dir.file("site"));
  auto r = run_command(bin() + " report " + shell_quote(dir.path()) + " -o " + shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(out);
  for (const char* p : {"index-1-a.html", "index-2-b.html"}) {
    EXPECT_NE(page.find(std::string("href=\"") + p + "\""), std::string::npos) << p;
    EXPECT_NE(slurp(dir.file(std::string("site/") + p)).find("href=\"index.html\""),
              std::string::npos);
  }
}

TEST(CliReport, AVariantAddsTheComparisonWithItsVerdict) {
  TempDir dir;
  auto r = run_command(bin() + " report " + shell_quote(kSample) + " --variant " +
                       shell_quote(std::string(SKILLSCOPE_DOCS) + "/variants/kick_only.pbtxt") +
                       " -o " + shell_quote(dir.file("r.html")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(dir.file("r.html"));
  EXPECT_NE(page.find("id=\"comparison\""), std::string::npos);
  EXPECT_NE(page.find("<table class=\"verdict\">"), std::string::npos);
}

TEST(CliReport, WithoutAnOutputIsAUsageError) {
  EXPECT_EQ(run_command(bin() + " report " + shell_quote(kSample)).exit_code, 2);
}

}  // namespace
}  // namespace skillscope
