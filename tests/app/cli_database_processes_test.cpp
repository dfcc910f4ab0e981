// The analysis database under real processes: kill -9 during `analyze --frames`,
// concurrent `analyze` runs on a new and on an existing database, a full disk.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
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

std::string synthetic_log(const TempDir& dir, const std::string& name, double seconds,
                          std::uint64_t seed) {
  const std::string path = dir.file(name);
  EXPECT_TRUE(testing::write_synthetic_match_file(path, seconds, seed).ok());
  return path;
}

pid_t spawn_analyze(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string b = SKILLSCOPE_BIN;
    argv.push_back(const_cast<char*>(b.c_str()));
    argv.push_back(const_cast<char*>("analyze"));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (FILE* null = std::fopen("/dev/null", "w"))
      dup2(fileno(null), STDOUT_FILENO);  // keep the test's output readable
    execv(b.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct DbState {
  bool integrity_ok = false;
  std::int64_t runs = 0, half_runs = 0;
  std::map<std::string, std::int64_t> decisions_per_log;
};

DbState inspect(const std::string& path) {
  DbState s;
  auto db = analyzers::store::Database::open_read_only(path);
  if (!db) return s;  // nothing committed yet: the schema itself is one transaction
  auto check = db->prepare("PRAGMA integrity_check");
  s.integrity_ok = check && check->step().value() && check->text(0) == "ok";
  auto q = db->prepare(
      "SELECT l.path, r.frames, (SELECT COUNT(*) FROM frame_decisions d WHERE d.run_id = r.id), "
      "(SELECT COUNT(*) FROM episodes e WHERE e.run_id = r.id) FROM runs r JOIN logs l ON l.id = "
      "r.log_id");
  while (q && q->step().value()) {
    ++s.runs;
    // A run without its frames or episodes would be a half-written one.
    if (q->int64(2) == 0 || q->int64(3) == 0) ++s.half_runs;
    s.decisions_per_log[q->text(0)] = q->int64(2);
  }
  return s;
}

std::string stats_json(const std::string& db) {
  auto r = run_command(bin() + " stats --db " + shell_quote(db) + " --format json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  for (auto& run : j) run.erase("run_id");
  return j.dump();
}

TEST(DatabaseProcesses, KillNineAtRandomPointsDuringAnalyzeFramesLeavesNoHalfRun) {
  TempDir dir;
  const std::string log = synthetic_log(dir, "m.log.gz", 60, 7);
  const std::string base_db = dir.file("base.db");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(wait_exit(spawn_analyze({log, "--db", base_db, "--frames", "-q"})), 0);
  const auto full_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0)
          .count();
  const DbState base = inspect(base_db);
  ASSERT_EQ(base.runs, 1);
  const std::string expected = stats_json(base_db);
  std::mt19937_64 rng(16);
  int killed_before_commit = 0, killed_after_commit = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const std::string db = dir.file("k" + std::to_string(trial) + ".db");
    const auto delay = std::chrono::milliseconds(
        static_cast<long>(rng() % static_cast<std::uint64_t>(full_ms + 50)));
    const pid_t pid = spawn_analyze({log, "--db", db, "--frames", "-q"});
    std::this_thread::sleep_for(delay);
    kill(pid, SIGKILL);
    wait_exit(pid);
    const DbState s = inspect(db);
    if (s.runs == 0) {
      ++killed_before_commit;
    } else {
      ++killed_after_commit;
      EXPECT_TRUE(s.integrity_ok) << "trial " << trial;
      EXPECT_EQ(s.half_runs, 0) << "trial " << trial;
      EXPECT_EQ(s.decisions_per_log, base.decisions_per_log) << "trial " << trial;
    }
    ASSERT_EQ(wait_exit(spawn_analyze({log, "--db", db, "--frames", "-q"})), 0)
        << "re-run, trial " << trial;
    EXPECT_EQ(stats_json(db), expected) << "trial " << trial;
    EXPECT_TRUE(inspect(db).integrity_ok);
  }
  std::printf("killed before the commit %d times, after it %d times (full run %lld ms)\n",
              killed_before_commit, killed_after_commit, static_cast<long long>(full_ms));
}

void concurrent_analyze(const TempDir& dir, const std::string& db, int n,
                        const std::vector<std::string>& logs) {
  std::vector<pid_t> pids;
  for (int i = 0; i < n; ++i)
    pids.push_back(spawn_analyze({logs[static_cast<std::size_t>(i)], "--db", db, "-q"}));
  for (pid_t p : pids) EXPECT_EQ(wait_exit(p), 0) << "a concurrent analyze failed";
  (void)dir;
}

TEST(DatabaseProcesses, TwoAndFourConcurrentAnalyzeRunsOnANewDatabaseAllLand) {
  TempDir dir;
  std::vector<std::string> logs;
  for (int i = 0; i < 4; ++i)
    logs.push_back(synthetic_log(dir, "c" + std::to_string(i) + ".log.gz", 8, 20 + i));
  for (int n : {2, 4}) {
    for (int trial = 0; trial < 5; ++trial) {
      const std::string db =
          dir.file("new" + std::to_string(n) + "_" + std::to_string(trial) + ".db");
      concurrent_analyze(dir, db, n, logs);
      EXPECT_EQ(inspect(db).runs, n) << n << " writers, trial " << trial;
    }
  }
}

TEST(DatabaseProcesses, TwoAndFourConcurrentAnalyzeRunsOnAnExistingDatabaseAllLand) {
  TempDir dir;
  std::vector<std::string> logs;
  for (int i = 0; i < 5; ++i)
    logs.push_back(synthetic_log(dir, "e" + std::to_string(i) + ".log.gz", 8, 40 + i));
  const std::string db = dir.file("old.db");
  ASSERT_EQ(wait_exit(spawn_analyze({logs[4], "--db", db, "-q"})), 0);
  for (int n : {2, 4}) {
    for (int trial = 0; trial < 3; ++trial) {
      concurrent_analyze(dir, db, n, logs);
      EXPECT_EQ(inspect(db).runs, std::max(n, 2) + 1) << n << " writers, trial " << trial;
    }
  }
}

// A full disk, made with RLIMIT_FSIZE (a file-size limit, with SIGXFSZ ignored so that the
// write fails with EFBIG as on a full disk): the error names the log, earlier runs stay.
TEST(DatabaseProcesses, AFullDiskNamesTheLogAndKeepsTheDatabaseConsistent) {
  TempDir dir;
  const std::string small = synthetic_log(dir, "small.log.gz", 5, 3);
  const std::string big = synthetic_log(dir, "big.log.gz", 120, 4);
  const std::string db = dir.file("full.db");
  ASSERT_EQ(wait_exit(spawn_analyze({small, "--db", db, "--frames", "-q"})), 0);
  const DbState before = inspect(db);
  ASSERT_EQ(before.runs, 1);
  // Room for a little growth only: the big run's frame decisions do not fit.
  const long blocks =
      1 + static_cast<long>(std::ifstream(db, std::ios::ate | std::ios::binary).tellg() / 512) + 8;
  auto r = run_command("sh -c " + shell_quote("trap '' XFSZ; ulimit -f " + std::to_string(blocks) +
                                              "; exec " + bin() + " analyze -q --frames " +
                                              shell_quote(big) + " --db " + shell_quote(db)));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(big), std::string::npos) << "the error names the log: " << r.err;
  const DbState after = inspect(db);
  EXPECT_TRUE(after.integrity_ok);
  EXPECT_EQ(after.runs, 1);
  EXPECT_EQ(after.decisions_per_log, before.decisions_per_log);
}

}  // namespace
}  // namespace skillscope
