// The database shared safely: concurrent creators, readers that never write, foreign
// SQLite files refused, bind errors reported.
#include <cstdio>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "analyzers/store/database.h"
#include "analyzers/store/run_writer.h"
#include "analyzers/store/schema.h"
#include "analyzers/store/stats_query.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers::store {
namespace {

AnalysisResult tiny_result() {
  AnalysisResult r;
  r.frames = 10;
  r.running_s = 1;
  KickEvent k;
  k.kicker = {world::TeamColor::kBlue, 3};
  k.time = Timestamp::from_seconds(1);
  r.kicks.push_back(k);
  return r;
}

std::int64_t count(Database& db, const std::string& sql) {
  auto q = db.prepare(sql);
  EXPECT_TRUE(q.ok()) << q.error().to_string();
  if (!q) return -1;
  auto row = q->step();
  EXPECT_TRUE(row.ok() && row.value());
  return q->int64(0);
}

// `n` processes each open `path` at the same moment and store one run of their own log.
void concurrent_writers(const std::string& path, int n) {
  std::vector<pid_t> kids;
  int go[2];
  ASSERT_EQ(pipe(go), 0);
  for (int i = 0; i < n; ++i) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(go[1]);
      char c;
      if (read(go[0], &c, 1) < 0) _exit(5);  // all start together when the pipe closes
      auto db = Database::open(path);
      if (!db) {
        std::fprintf(stderr, "writer %d: %s\n", i, db.error().to_string().c_str());
        _exit(3);
      }
      const LogRecord log{"/logs/" + std::to_string(i) + ".log", "hash" + std::to_string(i), "A",
                          "B", 10};
      auto id = write_run(*db, log, {"cfg", "test"}, tiny_result());
      _exit(id.ok() ? 0 : 4);
    }
    kids.push_back(pid);
  }
  close(go[0]);
  close(go[1]);
  for (pid_t pid : kids) {
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "a writer failed, status " << status;
  }
}

TEST(StoreSafety, ConcurrentWritersCreatingANewDatabaseAllLand) {
  for (int trial = 0; trial < 10; ++trial) {
    testing::TempDir dir;
    const std::string path = dir.file("new.db");
    concurrent_writers(path, 4);
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok()) << db.error().to_string();
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM runs"), 4) << "trial " << trial;
  }
}

TEST(StoreSafety, ConcurrentWritersOnAnExistingDatabaseAllLand) {
  testing::TempDir dir;
  const std::string path = dir.file("old.db");
  ASSERT_TRUE(Database::open(path).ok());
  for (int trial = 0; trial < 3; ++trial) concurrent_writers(path, 4);
  auto db = Database::open(path);
  ASSERT_TRUE(db.ok());
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM runs"), 4);  // the same logs again replace their runs
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM kicks"), 4);
}

TEST(StoreSafety, NewDatabaseCarriesTheApplicationId) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok());
  EXPECT_EQ(count(*db, "PRAGMA application_id"), kApplicationId);
  EXPECT_EQ(count(*db, "PRAGMA user_version"), kSchemaVersion);
}

TEST(StoreSafety, HasTableNamesOnlyTablesThatExist) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok());
  EXPECT_TRUE(db->has_table("logs"));
  EXPECT_TRUE(db->has_table("comparisons"));
  EXPECT_FALSE(db->has_table("no_such_table"));
  EXPECT_FALSE(db->has_table("logs' OR '1' = '1"));  // a bound name, not SQL
}

TEST(StoreSafety, ForeignSqliteFileIsRefusedAndLeftUnchanged) {
  testing::TempDir dir;
  const std::string path = dir.file("other.db");
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE notes(x); INSERT INTO notes VALUES (1);", nullptr,
                           nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  }
  for (bool read_only : {true, false}) {
    auto db = read_only ? Database::open_read_only(path) : Database::open(path);
    ASSERT_FALSE(db.ok());
    EXPECT_EQ(db.error().code, ErrorCode::kForeign);
    EXPECT_NE(db.error().to_string().find("not a skillscope analysis database"), std::string::npos)
        << db.error().to_string();
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(raw, "SELECT COUNT(*) FROM sqlite_master", -1, &q, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(q, 0), 1);  // no tables of ours were added
  sqlite3_finalize(q);
  sqlite3_close(raw);
}

TEST(StoreSafety, ReadOnlyOpenReadsADatabaseInAReadOnlyFolder) {
  if (geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  testing::TempDir dir;
  const std::string folder = dir.file("ro");
  ASSERT_EQ(mkdir(folder.c_str(), 0755), 0);
  const std::string path = folder + "/a.db";
  {
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(write_run(*db, {"/l.log", "h", "A", "B", 1}, {"cfg", "t"}, tiny_result()).ok());
  }
  ASSERT_EQ(chmod(folder.c_str(), 0555), 0);
  auto db = Database::open_read_only(path);
  EXPECT_TRUE(db.ok()) << db.error().to_string();
  if (db) {
    auto stats = query_stats(*db, {});
    EXPECT_TRUE(stats.ok()) << stats.error().to_string();
  }
  chmod(folder.c_str(), 0755);
}

TEST(StoreSafety, ReadOnlyOpenChangesNeitherTheJournalModeNorTheFile) {
  testing::TempDir dir;
  const std::string path = dir.file("a.db");
  {
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(write_run(*db, {"/l.log", "h", "A", "B", 1}, {"cfg", "t"}, tiny_result()).ok());
    ASSERT_TRUE(db->exec("PRAGMA journal_mode=DELETE").ok());
  }
  auto mode = [&] {
    sqlite3* raw = nullptr;
    EXPECT_EQ(sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt* q = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(raw, "PRAGMA journal_mode", -1, &q, nullptr), SQLITE_OK);
    EXPECT_EQ(sqlite3_step(q), SQLITE_ROW);
    std::string m = reinterpret_cast<const char*>(sqlite3_column_text(q, 0));
    sqlite3_finalize(q);
    sqlite3_close(raw);
    return m;
  };
  ASSERT_EQ(mode(), "delete");
  struct stat before {};
  ASSERT_EQ(stat(path.c_str(), &before), 0);
  {
    auto db = Database::open_read_only(path);
    ASSERT_TRUE(db.ok()) << db.error().to_string();
    EXPECT_TRUE(query_stats(*db, {}).ok());
    EXPECT_FALSE(db->exec("DELETE FROM runs").ok());  // a read-only connection
  }
  EXPECT_EQ(mode(), "delete");
  struct stat after {};
  ASSERT_EQ(stat(path.c_str(), &after), 0);
  EXPECT_EQ(before.st_mtim.tv_sec, after.st_mtim.tv_sec);
  EXPECT_EQ(before.st_mtim.tv_nsec, after.st_mtim.tv_nsec);
  EXPECT_EQ(access((path + "-wal").c_str(), F_OK), -1);
}

TEST(StoreSafety, ReadOnlyOpenOfAVersionOneDatabaseReadsTodaysViewsWithoutMigrating) {
  testing::TempDir dir;
  const std::string path = dir.file("v1.db");
  {
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(write_run(*db, {"/l.log", "h", "A", "B", 1}, {"cfg", "t"}, tiny_result()).ok());
    ASSERT_TRUE(
        db->exec("DROP VIEW match_figures; CREATE VIEW match_figures AS SELECT r.id AS run_id, "
                 "'blue' AS team, "
                 "0 AS goals FROM runs r; PRAGMA user_version = 1; PRAGMA application_id = 0;")
            .ok());
  }
  {
    auto db = Database::open_read_only(path);
    ASSERT_TRUE(db.ok()) << db.error().to_string();
    EXPECT_EQ(count(*db, "SELECT COUNT(own_goals) FROM match_figures"), 2);
  }
  auto db = Database::open_read_only(path);
  ASSERT_TRUE(db.ok());
  EXPECT_EQ(count(*db, "PRAGMA user_version"), 1);  // still version 1 on disk
}

TEST(StoreSafety, ReadOnlyOpenOfAMissingFileFailsWithoutCreatingIt) {
  testing::TempDir dir;
  const std::string path = dir.file("none.db");
  auto db = Database::open_read_only(path);
  ASSERT_FALSE(db.ok());
  EXPECT_EQ(db.error().code, ErrorCode::kNotFound);
  EXPECT_NE(access(path.c_str(), F_OK), 0);
}

TEST(StoreSafety, ABindToAMissingParameterIsReportedByStep) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok());
  auto q = db->prepare("SELECT ?1");
  ASSERT_TRUE(q.ok());
  q->bind(7, std::int64_t{1});
  auto r = q->step();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("parameter 7"), std::string::npos) << r.error().message;
}

TEST(StoreSafety, AFullDatabaseFailsTheWriteAndKeepsEarlierRuns) {
  testing::TempDir dir;
  const std::string path = dir.file("full.db");
  {
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(
        write_run(*db, {"/first.log", "h1", "A", "B", 1}, {"cfg", "t"}, tiny_result()).ok());
  }
  auto db = Database::open(path);
  ASSERT_TRUE(db.ok());
  // A disk that fills up: no page may be added beyond those in use now.
  const std::int64_t pages = count(*db, "PRAGMA page_count");
  ASSERT_TRUE(db->exec("PRAGMA max_page_count = " + std::to_string(pages)).ok());
  AnalysisResult big = tiny_result();
  for (int i = 0; i < 20000; ++i) big.kicks.push_back(big.kicks.front());
  auto id = write_run(*db, {"/second.log", "h2", "A", "B", 1}, {"cfg", "t"}, big);
  ASSERT_FALSE(id.ok());
  EXPECT_EQ(id.error().code, ErrorCode::kIo) << id.error().to_string();
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM runs"), 1);
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM logs"), 1);
}

}  // namespace
}  // namespace skillscope::analyzers::store
