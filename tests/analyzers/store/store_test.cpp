#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "analyzers/report/stats_format.h"
#include "analyzers/store/database.h"
#include "analyzers/store/run_reader.h"
#include "analyzers/store/run_writer.h"
#include "analyzers/store/schema.h"
#include "analyzers/store/stats_query.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers::store {
namespace {

using world::TeamColor;

PossessionEpisode episode(TeamColor team, std::uint32_t id, ObservedSkill skill, bool kicked,
                          std::optional<bool> threat, double t0) {
  PossessionEpisode e;
  e.robot = {team, id};
  e.start = Timestamp::from_seconds(t0);
  e.end = Timestamp::from_seconds(t0 + 1);
  e.observed = skill;
  e.end_reason = kicked ? EpisodeEnd::kKicked : EpisodeEnd::kLost;
  e.threat_at_start = threat;
  return e;
}

// Adds the kick and pass that end `e` to `r`, e naming the pass by its index.
void add_pass(AnalysisResult& r, PossessionEpisode& e, PassOutcome outcome,
              std::optional<RobotId> receiver) {
  PassEvent p;
  p.kick.kicker = e.robot;
  p.kick.time = e.end;
  p.outcome = outcome;
  p.receiver = receiver;
  p.end_time = e.end + Duration::seconds(1);
  p.length = 2;
  e.pass_index = r.passes.size();
  r.kicks.push_back(p.kick);
  r.passes.push_back(p);
}

// Blue: DM under threat twice (one pass completed), DR once lost; yellow: one AnotD pass
// intercepted.
AnalysisResult sample_result() {
  AnalysisResult r;
  r.frames = 1000;
  r.running_s = 100;
  r.blue_possession_s = 60;
  r.yellow_possession_s = 30;
  auto e1 = episode(TeamColor::kBlue, 1, ObservedSkill::kDribblingMove, true, true, 1);
  auto e2 = episode(TeamColor::kBlue, 2, ObservedSkill::kDribblingMove, true, true, 5);
  auto e3 = episode(TeamColor::kBlue, 3, ObservedSkill::kDribblingRotate, false, false, 9);
  auto e4 = episode(TeamColor::kYellow, 4, ObservedSkill::kAlignNonDribbling, true, true, 12);
  add_pass(r, e1, PassOutcome::kCompleted, RobotId{TeamColor::kBlue, 2});
  add_pass(r, e2, PassOutcome::kIntercepted, RobotId{TeamColor::kYellow, 4});
  add_pass(r, e4, PassOutcome::kIntercepted, RobotId{TeamColor::kBlue, 1});
  e1.sda_skill = "DM";
  e2.sda_skill = "DR";
  r.episodes = {e1, e2, e3, e4};
  r.steals.push_back({Timestamp::from_seconds(9.5), {TeamColor::kYellow, 5}, TeamColor::kBlue});
  return r;
}

LogRecord log_record(const std::string& hash = "abc123") {
  return {"/logs/final.log.gz", hash, "MRL", "CMDragons", 600};
}

TEST(Store, Table1CountsUsesAndThreatenedPassesPerObservedSkill) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok()) << db.error().to_string();
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, sample_result()).ok());
  auto stats = query_stats(*db, {});
  ASSERT_TRUE(stats.ok()) << stats.error().to_string();
  ASSERT_EQ(stats->size(), 1u);
  const auto& blue = (*stats)[0].teams[1];
  EXPECT_EQ(blue.name, "CMDragons");
  const auto& dm = blue.skills[3];
  EXPECT_EQ(dm.skill, "DM");
  EXPECT_EQ(dm.uses_success, 2);
  EXPECT_EQ(dm.uses_total, 2);
  EXPECT_EQ(dm.threat_pass_success, 1);
  EXPECT_EQ(dm.threat_pass_total, 2);
  const auto& dr = blue.skills[2];
  EXPECT_EQ(dr.uses_success, 0);
  EXPECT_EQ(dr.uses_total, 1);
  ASSERT_TRUE(blue.agreement);
  EXPECT_EQ(blue.agreement->agree_total, 1);
  EXPECT_EQ(blue.agreement->differ_total, 1);
  EXPECT_EQ(blue.figures.passes, 2);
  EXPECT_EQ(blue.figures.passes_completed, 1);
  EXPECT_EQ(blue.figures.interceptions, 1);  // yellow's pass that blue 1 got
  const auto& yellow = (*stats)[0].teams[0];
  EXPECT_EQ(yellow.figures.steals, 1);
  EXPECT_EQ(yellow.skills[1].threat_pass_total, 1);
  EXPECT_DOUBLE_EQ(blue.figures.possession_s, 60);
}

TEST(Store, AnalysingTheSameLogWithTheSameConfigReplacesItsRows) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok());
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, sample_result()).ok());
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, sample_result()).ok());
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg2", "0.1.0"}, sample_result()).ok());
  auto n = db->prepare(
      "SELECT (SELECT COUNT(*) FROM runs), (SELECT COUNT(*) FROM episodes), (SELECT COUNT(*) FROM "
      "logs)");
  ASSERT_TRUE(n.ok());
  ASSERT_TRUE(n->step().value());
  EXPECT_EQ(n->int64(0), 2);  // cfg1 once, cfg2 once
  EXPECT_EQ(n->int64(1), 8);  // 4 episodes per run
  EXPECT_EQ(n->int64(2), 1);
}

TEST(Store, FilterByTeamNameAndLogPattern) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok());
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, sample_result()).ok());
  StatsFilter f;
  f.team = "MRL";
  auto s = query_stats(*db, f);
  ASSERT_TRUE(s.ok());
  ASSERT_EQ((*s)[0].teams.size(), 1u);
  EXPECT_EQ((*s)[0].teams[0].color, "yellow");
  f.log_pattern = "*semi*";
  EXPECT_TRUE(query_stats(*db, f)->empty());
}

TEST(Store, ProcessKilledMidTransactionLeavesTheDatabaseConsistent) {
  testing::TempDir dir;
  const std::string path = dir.file("k.db");
  {
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(write_run(*db, log_record("first"), {"cfg1", "0.1.0"}, sample_result()).ok());
  }
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    auto db = Database::open(path);
    if (!db) _exit(3);
    (void)db->exec("BEGIN IMMEDIATE");
    (void)db->exec("DELETE FROM runs");
    (void)db->exec("INSERT INTO logs(path, content_hash) VALUES ('x', 'second')");
    kill(getpid(), SIGKILL);  // dies inside the transaction
    _exit(4);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  auto db = Database::open(path);
  ASSERT_TRUE(db.ok()) << db.error().to_string();
  auto check = db->prepare("PRAGMA integrity_check");
  ASSERT_TRUE(check->step().value());
  EXPECT_EQ(check->text(0), "ok");
  auto n = db->prepare(
      "SELECT (SELECT COUNT(*) FROM runs), (SELECT COUNT(*) FROM logs), (SELECT COUNT(*) FROM "
      "episodes)");
  ASSERT_TRUE(n->step().value());
  EXPECT_EQ(n->int64(0), 1);
  EXPECT_EQ(n->int64(1), 1);
  EXPECT_EQ(n->int64(2), 4);
}

TEST(Store, NewerSchemaVersionIsRefused) {
  testing::TempDir dir;
  {
    auto db = Database::open(dir.file("v.db"));
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(db->exec("PRAGMA user_version = 99").ok());
  }
  auto db = Database::open(dir.file("v.db"));
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("newer"), std::string::npos);
}

TEST(Store, AnOwnGoalCountsAmongTheOtherTeamsGoals) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok());
  AnalysisResult r = sample_result();
  auto own = episode(TeamColor::kYellow, 3, ObservedSkill::kKick, true, false, 20);
  add_pass(r, own, PassOutcome::kOwnGoal, std::nullopt);
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, r).ok());
  auto q = db->prepare("SELECT team, goals, own_goals FROM match_figures ORDER BY team");
  ASSERT_TRUE(q.ok());
  ASSERT_TRUE(q->step().value());
  EXPECT_EQ(q->text(0), "blue");
  EXPECT_EQ(q->int64(1), 1);
  EXPECT_EQ(q->int64(2), 0);
  ASSERT_TRUE(q->step().value());
  EXPECT_EQ(q->text(0), "yellow");
  EXPECT_EQ(q->int64(1), 0);
  EXPECT_EQ(q->int64(2), 1);
}

TEST(Store, VersionOneDatabaseIsMigratedKeepingItsRows) {
  testing::TempDir dir;
  const std::string path = dir.file("v1.db");
  {
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, sample_result()).ok());
    // What version 1 had: the same tables, a match_figures view without own_goals.
    ASSERT_TRUE(db->exec("DROP VIEW match_figures; CREATE VIEW match_figures AS SELECT r.id AS "
                         "run_id, 'blue' AS team, "
                         "0 AS goals FROM runs r; PRAGMA user_version = 1;")
                    .ok());
  }
  auto db = Database::open(path);
  ASSERT_TRUE(db.ok()) << db.error().to_string();
  auto v = db->prepare("PRAGMA user_version");
  ASSERT_TRUE(v->step().value());
  EXPECT_EQ(v->int64(0), kSchemaVersion);
  auto q = db->prepare("SELECT COUNT(*), SUM(own_goals) FROM match_figures");
  ASSERT_TRUE(q.ok()) << q.error().to_string();
  ASSERT_TRUE(q->step().value());
  EXPECT_EQ(q->int64(0), 2);  // both teams of the one run kept
  EXPECT_EQ(q->int64(1), 0);
}

TEST(Store, VersionFourDatabaseReadsConfidenceOneAndGainsTheColumnWhenWritten) {
  testing::TempDir dir;
  const std::string path = dir.file("v4.db");
  {
    auto db = Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, sample_result()).ok());
    // What version 4 had: episodes without a confidence.
    ASSERT_TRUE(
        db->exec("ALTER TABLE episodes DROP COLUMN confidence; PRAGMA user_version = 4;").ok());
  }
  {
    auto ro = Database::open_read_only(path);
    ASSERT_TRUE(ro.ok()) << ro.error().to_string();
    auto run = read_run(*ro, log_record().content_hash, std::string("cfg1"));
    ASSERT_TRUE(run.ok()) << run.error().to_string();
    ASSERT_TRUE(run->has_value());
    ASSERT_FALSE((*run)->result.episodes.empty());
    for (const auto& e : (*run)->result.episodes) EXPECT_EQ(e.confidence, 1.0);
  }
  auto db = Database::open(path);
  ASSERT_TRUE(db.ok()) << db.error().to_string();
  auto v = db->prepare(
      "SELECT (SELECT user_version FROM pragma_user_version), (SELECT COUNT(*) "
      "FROM pragma_table_info('episodes') WHERE name = 'confidence')");
  ASSERT_TRUE(v->step().value());
  EXPECT_EQ(v->int64(0), kSchemaVersion);
  EXPECT_EQ(v->int64(1), 1);
}

TEST(Store, EpisodeConfidenceIsStoredAndReadBack) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("c.db"));
  ASSERT_TRUE(db.ok());
  auto result = sample_result();
  ASSERT_FALSE(result.episodes.empty());
  result.episodes[0].confidence = 0.375;
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, result).ok());
  auto run = read_run(*db, log_record().content_hash, std::string("cfg1"));
  ASSERT_TRUE(run.ok() && run->has_value());
  EXPECT_EQ((*run)->result.episodes[0].confidence, 0.375);
}

TEST(Store, UnwritableLocationIsAnErrorNamingIt) {
  auto db = Database::open("/nonexistent/dir/x.db");
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().to_string().find("/nonexistent/dir/x.db"), std::string::npos);
}

TEST(StatsFormat, MarkdownShowsTheTable1LayoutAndLatexEscapes) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, sample_result()).ok());
  auto s = query_stats(*db, {});
  const std::string md = report::format_stats(*s, report::Format::kMarkdown);
  EXPECT_NE(md.find("| Skill | Total # of uses (Success/Total) | P + Pass (Success/Total) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| DM | 2/2 | 1/2 |"), std::string::npos) << md;
  const std::string tex = report::format_stats(*s, report::Format::kLatex);
  EXPECT_NE(tex.find("$D_M$ & 2/2 & 1/2"), std::string::npos) << tex;
  const std::string csv = report::format_stats(*s, report::Format::kCsv);
  EXPECT_NE(csv.find("/logs/final.log.gz,blue,CMDragons,DM,2,2,1,2,1"), std::string::npos) << csv;
  const std::string json = report::format_stats(*s, report::Format::kJson);
  EXPECT_NE(json.find("\"uses_total\": 2"), std::string::npos);
  EXPECT_FALSE(report::parse_format("xml"));
}

TEST(RunReader, AnEpisodeReadBackNamesByIndexThePassItsKickMade) {
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok());
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, sample_result()).ok());
  auto run = read_run(*db, "abc123");
  ASSERT_TRUE(run.ok() && run->has_value());
  const auto& eps = (*run)->result.episodes;
  ASSERT_EQ(eps.size(), 4u);
  int with_pass = 0;
  const auto& passes = (*run)->result.passes;
  for (const auto& e : eps) {
    if (!e.pass_index) continue;
    ++with_pass;
    ASSERT_LT(*e.pass_index, passes.size());
    EXPECT_EQ(passes[*e.pass_index].kick.kicker, e.robot);
    EXPECT_EQ(passes[*e.pass_index].kick.time, e.end);
  }
  EXPECT_EQ(with_pass, 3);
  EXPECT_FALSE(eps[2].pass_index);  // the DR episode was lost
  EXPECT_EQ(passes.at(*eps[1].pass_index).outcome, PassOutcome::kIntercepted);
}

TEST(RunWriter, AnEpisodesPassIdIsTheRowOfThePassAtItsIndexEvenWhenTwoPassesShareAKickKey) {
  // Two passes with one kick key (a kick time repeated by a second log segment): the
  // episode names its own pass, not the last one written with that key.
  testing::TempDir dir;
  auto db = Database::open(dir.file("a.db"));
  ASSERT_TRUE(db.ok());
  AnalysisResult r;
  auto first = episode(TeamColor::kBlue, 1, ObservedSkill::kKick, true, true, 1);
  auto second = episode(TeamColor::kBlue, 1, ObservedSkill::kKick, true, true, 1);
  add_pass(r, first, PassOutcome::kCompleted, RobotId{TeamColor::kBlue, 2});
  add_pass(r, second, PassOutcome::kIntercepted, RobotId{TeamColor::kYellow, 2});
  r.episodes = {first, second};
  ASSERT_TRUE(write_run(*db, log_record(), {"cfg1", "0.1.0"}, r).ok());
  auto q = db->prepare(
      "SELECT p.outcome FROM episodes e JOIN passes p ON p.id = e.pass_id ORDER BY e.id");
  ASSERT_TRUE(q.ok());
  ASSERT_TRUE(q->step().value());
  EXPECT_EQ(q->text(0), "completed");
  ASSERT_TRUE(q->step().value());
  EXPECT_EQ(q->text(0), "intercepted");
}

}  // namespace
}  // namespace skillscope::analyzers::store
