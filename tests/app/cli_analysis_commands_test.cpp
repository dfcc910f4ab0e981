// analyze, stats and events, run as a user runs them.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "analyzers/store/database.h"
#include "core/log/log_writer.h"
#include "tests/support/run_command.h"
#include "tests/support/synthetic_match.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;
using testing::TempDir;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }
const std::string kGrSim = std::string(SKILLSCOPE_SHARED_DATA) + "/grsim_divB_s1_seed11.log.gz";

std::string synthetic_log(const TempDir& dir, const std::string& name, double seconds,
                          std::uint64_t seed) {
  const std::string path = dir.file(name);
  EXPECT_TRUE(testing::write_synthetic_match_file(path, seconds, seed).ok());
  return path;
}

TEST(CliAnalyze, GrSimRecordingGivesTable1AndEvents) {
  if (!std::ifstream(kGrSim)) GTEST_SKIP() << "no " << kGrSim;
  TempDir dir;
  const std::string db = dir.file("a.db");
  auto r = run_command(bin() + " analyze " + shell_quote(kGrSim) + " --db " + shell_quote(db));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("11 kicks"), std::string::npos) << r.out;
  auto s = run_command(bin() + " stats --db " + shell_quote(db) + " --format json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  auto j = nlohmann::json::parse(s.out);
  ASSERT_EQ(j.size(), 1u);
  ASSERT_EQ(j[0]["teams"].size(), 2u);
  EXPECT_EQ(j[0]["teams"][0]["name"], "Holdout Yellow");
  EXPECT_EQ(j[0]["teams"][0]["figures"]["goals"], 1);
  EXPECT_EQ(j[0]["teams"][0]["table1"].size(), 4u);
  auto e = run_command(bin() + " events --db " + shell_quote(db) + " --type kicks");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(std::count(e.out.begin(), e.out.end(), '\n'), 12);  // header + 11 kicks
  auto g = run_command(bin() + " events --db " + shell_quote(db) + " --type passes --json");
  auto passes = nlohmann::json::parse(g.out);
  int goals = 0;
  for (const auto& p : passes) goals += p["outcome"] == "goal" && p["goal_confirmed"] == 1;
  EXPECT_EQ(goals, 1);  // confirmed by the referee's goal event
  // Again with the same configuration: the rows are replaced, not added.
  ASSERT_EQ(
      run_command(bin() + " analyze " + shell_quote(kGrSim) + " --db " + shell_quote(db)).exit_code,
      0);
  auto again = run_command(bin() + " events --db " + shell_quote(db) + " --type kicks");
  EXPECT_EQ(again.out, e.out);
}

TEST(CliEvents, OnADatabaseWithoutTheComparisonTablesListsNoComparisonRowsAndSucceeds) {
  TempDir dir;
  const std::string db = dir.file("v2.db");
  ASSERT_EQ(run_command(bin() + " analyze " + shell_quote(synthetic_log(dir, "a.log", 20, 1)) +
                        " --db " + shell_quote(db) + " -q")
                .exit_code,
            0);
  {
    // What a version 2 database holds: no comparisons, divergences or rollouts tables.
    auto w = analyzers::store::Database::open(db);
    ASSERT_TRUE(w.ok()) << w.error().to_string();
    ASSERT_TRUE(w->exec("DROP TABLE rollouts; DROP TABLE divergences; DROP TABLE comparisons; "
                        "PRAGMA user_version = 2;")
                    .ok());
  }
  for (const char* type : {"comparisons", "divergences", "rollouts"}) {
    SCOPED_TRACE(type);
    auto json =
        run_command(bin() + " events --db " + shell_quote(db) + " --type " + type + " --json");
    EXPECT_EQ(json.exit_code, 0) << json.err;
    EXPECT_EQ(json.out, "[]\n");
    auto csv = run_command(bin() + " events --db " + shell_quote(db) + " --type " + type);
    EXPECT_EQ(csv.exit_code, 0) << csv.err;
    EXPECT_EQ(csv.out, "");
  }
  // The run tables are there: their rows are listed.
  auto kicks = run_command(bin() + " events --db " + shell_quote(db) + " --type kicks");
  EXPECT_EQ(kicks.exit_code, 0) << kicks.err;
  EXPECT_EQ(kicks.out.rfind("log,id,run_id,t_ns,", 0), 0u) << kicks.out;
}

TEST(CliAnalyze, ParallelJobsGiveTheSameDatabaseAsOne) {
  TempDir dir;
  synthetic_log(dir, "a.log.gz", 20, 1);
  synthetic_log(dir, "b.log.gz", 15, 2);
  synthetic_log(dir, "c.log.gz", 10, 3);
  for (const char* jobs : {"1", "2"}) {
    auto r =
        run_command(bin() + " analyze " + shell_quote(dir.path()) + " --db " +
                    shell_quote(dir.file(std::string("j") + jobs + ".db")) + " --jobs " + jobs);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* type : {"kicks", "passes", "episodes", "threats", "possession"}) {
    auto one =
        run_command(bin() + " events --db " + shell_quote(dir.file("j1.db")) + " --type " + type);
    auto two =
        run_command(bin() + " events --db " + shell_quote(dir.file("j2.db")) + " --type " + type);
    EXPECT_EQ(one.out, two.out) << type;
  }
  auto s1 = run_command(bin() + " stats --db " + shell_quote(dir.file("j1.db")) + " --format json");
  auto s2 = run_command(bin() + " stats --db " + shell_quote(dir.file("j2.db")) + " --format json");
  EXPECT_EQ(s1.out, s2.out);
  EXPECT_EQ(nlohmann::json::parse(s1.out).size(), 3u);
}

TEST(CliAnalyze, MissingInputFailsButTheOthersAreStored) {
  TempDir dir;
  const std::string good = synthetic_log(dir, "good.log.gz", 5, 1);
  auto r = run_command(bin() + " analyze " + shell_quote(dir.file("nope.log")) + " " +
                       shell_quote(good) + " --db " + shell_quote(dir.file("a.db")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nope.log"), std::string::npos);
  auto s = run_command(bin() + " stats --db " + shell_quote(dir.file("a.db")) + " --format json");
  EXPECT_EQ(nlohmann::json::parse(s.out).size(), 1u);
}

TEST(CliAnalyze, BadConfigNamesTheFieldAndWritesNothing) {
  TempDir dir;
  const std::string good = synthetic_log(dir, "good.log.gz", 2, 1);
  std::ofstream(dir.file("bad.pbtxt")) << "analyzers { kick { min_speed: -3 } }\n";
  auto r = run_command(bin() + " analyze " + shell_quote(good) + " --db " +
                       shell_quote(dir.file("a.db")) + " --config " +
                       shell_quote(dir.file("bad.pbtxt")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("analyzers.kick.min_speed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(dir.file("a.db")));
}

TEST(CliAnalyze, AnotherConfigIsAnotherRun) {
  TempDir dir;
  const std::string good = synthetic_log(dir, "good.log.gz", 3, 1);
  std::ofstream(dir.file("v.pbtxt")) << "skills { sda { delta: 0.3 } }\n";
  const std::string db = shell_quote(dir.file("a.db"));
  ASSERT_EQ(run_command(bin() + " analyze " + shell_quote(good) + " --db " + db).exit_code, 0);
  ASSERT_EQ(run_command(bin() + " analyze " + shell_quote(good) + " --db " + db + " --config " +
                        shell_quote(dir.file("v.pbtxt")))
                .exit_code,
            0);
  auto j = nlohmann::json::parse(run_command(bin() + " stats --db " + db + " --format json").out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_NE(j[0]["config_hash"], j[1]["config_hash"]);
}

std::map<std::string, std::int64_t> frames_per_log(const std::string& db_path) {
  auto db = analyzers::store::Database::open(db_path);
  EXPECT_TRUE(db.ok());
  std::map<std::string, std::int64_t> out;
  if (!db) return out;
  auto check = db->prepare("PRAGMA integrity_check");
  EXPECT_TRUE(check->step().value());
  EXPECT_EQ(check->text(0), "ok");
  auto q = db->prepare("SELECT l.path, r.frames FROM runs r JOIN logs l ON l.id = r.log_id");
  while (q->step().value()) out[q->text(0)] = q->int64(1);
  return out;
}

TEST(CliAnalyze, KilledMidRunLeavesAConsistentDatabase) {
  TempDir dir;
  for (int i = 0; i < 4; ++i)
    synthetic_log(dir, "m" + std::to_string(i) + ".log.gz", 300, static_cast<std::uint64_t>(i + 1));
  const std::string db = dir.file("k.db");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string bin_path = SKILLSCOPE_BIN;
    execl(bin_path.c_str(), bin_path.c_str(), "analyze", dir.path().c_str(), "--db", db.c_str(),
          "-q", static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const auto before = frames_per_log(db);  // what had been committed when it died
  std::printf("killed after %zu of 4 logs were stored\n", before.size());
  auto r = run_command(bin() + " analyze " + shell_quote(dir.path()) + " --db " + shell_quote(db) +
                       " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto after = frames_per_log(db);
  EXPECT_EQ(after.size(), 4u);
  for (const auto& [path, frames] : before)
    EXPECT_EQ(after.at(path), frames) << path << " was stored half";
}

}  // namespace
}  // namespace skillscope
