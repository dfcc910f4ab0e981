// `skillscope compare` and `skillscope config diff`, run as a user runs them.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/synthetic_match.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;
using testing::TempDir;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }

std::string write_file(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

class CompareCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    ASSERT_TRUE(testing::write_synthetic_match_file(log(), 15, 3).ok());
    write_file(*dir_, "k.pbtxt", "skills { sda { kick_only: true } }\n");
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string log() { return dir_->file("match.log.gz"); }
  static std::string variant(const std::string& name) { return dir_->file(name); }
  static std::string compare(const std::string& args) {
    return bin() + " compare " + shell_quote(log()) + " " + args;
  }
  static TempDir* dir_;
};
TempDir* CompareCli::dir_ = nullptr;

TEST_F(CompareCli, OutputIsTheSameBytesForOneAndTwoJobs) {
  const std::string args = "--variant default --variant " + shell_quote(variant("k.pbtxt")) +
                           " --format json --episodes";
  const auto one = run_command(compare(args + " --jobs 1"));
  const auto two = run_command(compare(args + " --jobs 2"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const auto j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["summary"]["rows"].size(), 2u);
}

TEST_F(CompareCli, AVariantGivenTwiceIsAUsageError) {
  const auto r = run_command(compare("--variant default --variant default"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("given twice"), std::string::npos) << r.err;
}

TEST_F(CompareCli, FewerThanTwoVariantsIsAUsageError) {
  EXPECT_EQ(run_command(compare("")).exit_code, 2);
  EXPECT_EQ(run_command(compare("--variant default")).exit_code, 2);
}

TEST_F(CompareCli, AnOutOfRangeVariantNamesItsFileLineAndField) {
  const auto bad = write_file(*dir_, "bad.pbtxt", "skills {\n  sda {\n    delta: 1.5\n  }\n}\n");
  const auto r = run_command(compare("--variant default --variant " + shell_quote(bad)));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skills.sda.delta"), std::string::npos) << r.err;
}

TEST_F(CompareCli, AVariantThatDoesNotParseNamesItsFileAndLine) {
  const auto bad = write_file(*dir_, "typo.pbtxt", "skills {\n  sda { dleta: 1 }\n}\n");
  const auto r = run_command(compare("--variant " + shell_quote(bad) + " --variant default"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("dleta"), std::string::npos) << r.err;
}

TEST_F(CompareCli, ALogThatFailsIsReportedAndTheOthersCompared) {
  const auto junk = write_file(*dir_, "junk.log", "this is not a log");
  const auto r = run_command(bin() + " compare " + shell_quote(junk) + " " + shell_quote(log()) +
                             " --variant default --variant " + shell_quote(variant("k.pbtxt")) +
                             " --format csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(junk), std::string::npos) << r.err;
  EXPECT_NE(r.out.find(log() + ",default,"), std::string::npos) << r.out.substr(0, 400);
}

TEST_F(CompareCli, StoredComparisonsShowInStatsAndEvents) {
  const std::string db = dir_->file("c.db");
  const auto r = run_command(compare("--variant default --variant " +
                                     shell_quote(variant("k.pbtxt")) + " --db " + shell_quote(db)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stats =
      run_command(bin() + " stats --db " + shell_quote(db) + " --comparisons --format csv");
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  EXPECT_NE(stats.out.find(log() + ",default,"), std::string::npos) << stats.out;
  const auto events =
      run_command(bin() + " events --db " + shell_quote(db) + " --type divergences --json");
  ASSERT_EQ(events.exit_code, 0) << events.err;
  const auto j = nlohmann::json::parse(events.out);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j[0]["rank"], 1);
  EXPECT_EQ(j[0]["variant_skill"], "K");
}

TEST_F(CompareCli, RolloutsAreTheSameBytesForOneAndTwoJobsAndStored) {
  const std::string db = dir_->file("r.db");
  const std::string args = "--variant default --variant " + shell_quote(variant("k.pbtxt")) +
                           " --format json --rollouts 2 --max-spans 2 --horizon 0.5";
  const auto one = run_command(compare(args + " --jobs 1"));
  const auto two = run_command(compare(args + " --jobs 2 --db " + shell_quote(db)));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const auto j = nlohmann::json::parse(one.out);
  ASSERT_TRUE(j.contains("rollouts"));
  ASSERT_TRUE(j.contains("rollout_differences"));
  const auto& pooled = j["rollout_differences"]["rows"].back();
  EXPECT_EQ(pooled["rank"], "all");
  EXPECT_EQ(j["rollouts"]["rows"].size(), 2 * (j["rollout_differences"]["rows"].size() - 1));
  const auto events =
      run_command(bin() + " events --db " + shell_quote(db) + " --type rollouts --json");
  ASSERT_EQ(events.exit_code, 0) << events.err;
  EXPECT_EQ(nlohmann::json::parse(events.out).size(), j["rollouts"]["rows"].size());
  const auto stats =
      run_command(bin() + " stats --db " + shell_quote(db) + " --comparisons --format md");
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  EXPECT_NE(stats.out.find("Stored counterfactual rollouts"), std::string::npos) << stats.out;
}

TEST_F(CompareCli, BadRolloutOptionsAreUsageErrorsNamingTheOption) {
  const std::string base = "--variant default --variant " + shell_quote(variant("k.pbtxt"));
  for (const std::string& bad :
       {std::string("--rollouts 0"), std::string("--rollouts 2 --horizon -1"),
        std::string("--rollouts 2 --horizon nan"), std::string("--rollouts 2 --opponent foo"),
        std::string("--rollouts 2 --max-spans 0"), std::string("--rollouts 2 --pressers 12")}) {
    const auto r = run_command(compare(base + " " + bad));
    EXPECT_EQ(r.exit_code, 2) << bad;
    const std::string option = bad.substr(bad.rfind("--"), bad.rfind(' ') - bad.rfind("--"));
    EXPECT_NE(r.err.find(option), std::string::npos) << bad << ": " << r.err;
  }
  const auto alone = run_command(compare(base + " --horizon 2"));
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.err.find("--horizon needs --rollouts"), std::string::npos) << alone.err;
}

TEST(ConfigDiffCli, PrintsTheFieldsThatDifferWithBothValues) {
  TempDir dir;
  const auto a = write_file(dir, "a.pbtxt", "skills { sda { delta: 0.2 } }\n");
  const auto b = write_file(dir, "b.pbtxt", "skills { sda { delta: 0.05 m_enter: 1.0 } }\n");
  const auto r = run_command(bin() + " config diff " + shell_quote(a) + " " + shell_quote(b));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("skills.sda.delta: 0.2 -> 0.05\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("skills.sda.m_enter: 0.5 -> 1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 fields differ"), std::string::npos) << r.out;
}

TEST(ConfigDiffCli, AConfigAgainstItselfHasNoDifferences) {
  const auto r = run_command(bin() + " config diff default default");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("0 fields differ"), std::string::npos) << r.out;
}

TEST(ConfigDiffCli, AMissingFileFailsNamingIt) {
  const auto r = run_command(bin() + " config diff default /nonexistent/v.pbtxt");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/v.pbtxt"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace skillscope
