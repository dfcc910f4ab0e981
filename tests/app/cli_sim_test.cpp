// The simulator's commands, run as a user runs them.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }

TEST(CliSim, ExperimentCellWithTheSdaReportsItsCounts) {
  auto r = run_command(
      bin() + " sim exp1 --opponent drive --dT 260 --approach sda --episodes 3 --seed 4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["episodes"], 3);
  EXPECT_EQ(j["successes"].get<int>() + j["steals"].get<int>() + j["out_of_bounds"].get<int>() +
                j["timeouts"].get<int>(),
            3);
  auto again = run_command(
      bin() + " sim exp1 --opponent drive --dT 260 --approach sda --episodes 3 --seed 4 --json");
  auto k = nlohmann::json::parse(again.out);
  j.erase("wall_time_s");
  k.erase("wall_time_s");
  EXPECT_EQ(j, k);  // the same seed gives the same cell
}

TEST(CliSim, TableCommandPrintsThePapersLayout) {
  auto r = run_command(bin() + " sim table3 --episodes 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("EXP2"), std::string::npos);
  EXPECT_NE(r.out.find("| D_M |"), std::string::npos);
  EXPECT_NE(r.out.find("(paper 96)"), std::string::npos);
}

TEST(CliSim, OutOfRangeSimFieldInTheConfigFailsNamingIt) {
  testing::TempDir dir;
  const auto path = dir.file("bad.pbtxt");
  std::ofstream(path) << "sim { experiment { timeout: -1 } }\n";
  for (const std::string cmd : {" sim exp1 --dT 260 --episodes 1", " sim table2 --episodes 1",
                                " sim match --duration 1 -o x.log --truth x.json"}) {
    auto r = run_command(bin() + cmd + " --config " + shell_quote(path));
    EXPECT_EQ(r.exit_code, 1) << cmd;
    EXPECT_NE(r.err.find("sim.experiment.timeout"), std::string::npos) << cmd << ": " << r.err;
  }
}

TEST(CliSim, SimFieldInTheConfigChangesTheCell) {
  testing::TempDir dir;
  const auto path = dir.file("slow.pbtxt");
  // A 0.2 s timeout ends every episode before the baseline can pass.
  std::ofstream(path) << "sim { experiment { timeout: 0.2 } }\n";
  auto r = run_command(bin() + " sim exp1 --dT 860 --approach kick --episodes 3 --json --config " +
                       shell_quote(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["timeouts"], 3);
}

TEST(CliSim, MatchWritesALogThatAnalyzeReads) {
  testing::TempDir dir;
  auto r = run_command(bin() + " sim match --duration 8 --seed 3 -o " +
                       shell_quote(dir.file("m.log.gz")) + " --truth " +
                       shell_quote(dir.file("m.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir.file("m.json"));
  EXPECT_EQ(nlohmann::json::parse(in)["seed"], 3);
  auto a = run_command(bin() + " analyze " + shell_quote(dir.file("m.log.gz")) + " --db " +
                       shell_quote(dir.file("a.db")) + " -q");
  EXPECT_EQ(a.exit_code, 0) << a.err;
}

TEST(CliSim, MatchTakesASkillsConfigurationPerTeam) {
  testing::TempDir dir;
  std::ofstream(dir.file("k.pbtxt")) << "skills { sda { kick_only: true } }\n";
  auto match = [&](const std::string& name, const std::string& options) {
    return run_command(bin() + " sim match --duration 10 --seed 2 -o " +
                       shell_quote(dir.file(name + ".log")) + " --truth " +
                       shell_quote(dir.file(name + ".json")) + options);
  };
  ASSERT_EQ(match("plain", "").exit_code, 0);
  ASSERT_EQ(match("same", " --yellow-config " + shell_quote(dir.file("k.pbtxt")) +
                              " --blue-config " + shell_quote(dir.file("k.pbtxt")))
                .exit_code,
            0);
  ASSERT_EQ(match("yellow_k", " --yellow-config " + shell_quote(dir.file("k.pbtxt"))).exit_code, 0);
  auto executed = [&](const std::string& name, const std::string& team) {
    std::ifstream in(dir.file(name + ".json"));
    std::set<std::string> labels;
    const auto truth = nlohmann::json::parse(in);
    for (const auto& s : truth["executed"]) {
      if (s["robot"]["team"] == team) labels.insert(s["label"].get<std::string>());
    }
    return labels;
  };
  // Kick-only robots never run a maneuvering skill; robots on the defaults do.
  auto maneuvers = [&](const std::string& name, const std::string& team) {
    int n = 0;
    for (const auto& l : executed(name, team)) n += l == "DR" || l == "DM" || l == "AnotD";
    return n;
  };
  EXPECT_GT(maneuvers("plain", "yellow") + maneuvers("plain", "blue"), 0);
  EXPECT_EQ(maneuvers("same", "yellow") + maneuvers("same", "blue"), 0);
  EXPECT_EQ(maneuvers("yellow_k", "yellow"), 0);
  const auto bad = match("bad", " --blue-config " + shell_quote(dir.file("missing.pbtxt")));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--blue-config"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("missing.pbtxt"), std::string::npos) << bad.err;
}

TEST(CliSim, UnknownExperimentAndMissingOptionsAreUsageErrors) {
  EXPECT_EQ(run_command(bin() + " sim exp3 --dT 260").exit_code, 2);
  EXPECT_EQ(run_command(bin() + " sim exp1").exit_code, 2);
  EXPECT_EQ(run_command(bin() + " sim match --duration 5").exit_code, 2);
}

}  // namespace
}  // namespace skillscope
