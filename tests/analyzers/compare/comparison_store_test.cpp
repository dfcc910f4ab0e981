#include "analyzers/compare/comparison_store.h"

#include <gtest/gtest.h>

#include "analyzers/compare/rollout_store.h"
#include "analyzers/store/schema.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers {
namespace {

using skills::Skill;

VariantDecision at(std::uint64_t index, Skill s) {
  VariantDecision d;
  d.frame_index = index;
  d.t_rel = static_cast<double>(index) / 60.0;
  d.time = Timestamp::from_seconds(d.t_rel);
  d.skill = s;
  d.e = 0.05;
  return d;
}

LogComparison one_log() {
  LogComparison l;
  l.log.path = "x.log";
  l.log.content_hash = "abc";
  std::vector<VariantDecision> base, var;
  for (std::uint64_t i = 0; i < 10; ++i) {
    base.push_back(at(i, i < 4 ? Skill::kDribbleMove : Skill::kKick));
    var.push_back(at(i, Skill::kKick));
  }
  l.decisions = {10, 10};
  l.pairs = {compare_decisions(base, var, 0.1)};
  return l;
}

std::int64_t count(store::Database& db, const std::string& sql) {
  auto q = db.prepare(sql);
  EXPECT_TRUE(q.ok()) << q.error().to_string();
  EXPECT_TRUE(q->step().value());
  return q->int64(0);
}

const std::vector<Variant> kVariants = {{"default", "h0"}, {"k.pbtxt", "h1"}};

TEST(ComparisonStore, WritesTheComparisonAndItsSpans) {
  testing::TempDir dir;
  auto db = store::Database::open(dir.file("c.db"));
  ASSERT_TRUE(db.ok());
  ASSERT_TRUE(write_comparisons(*db, one_log(), kVariants, "both", "test").ok());
  EXPECT_EQ(count(*db, "SELECT agree_frames FROM comparisons"), 6);
  EXPECT_EQ(
      count(*db,
            "SELECT COUNT(*) FROM divergences WHERE baseline_skill = 'DM' AND variant_skill = 'K'"),
      1);
  EXPECT_EQ(count(*db, "SELECT frames FROM divergences"), 4);
}

TEST(ComparisonStore, TheSameComparisonWrittenAgainReplacesTheFirst) {
  testing::TempDir dir;
  auto db = store::Database::open(dir.file("c.db"));
  ASSERT_TRUE(write_comparisons(*db, one_log(), kVariants, "both", "test").ok());
  ASSERT_TRUE(write_comparisons(*db, one_log(), kVariants, "both", "test").ok());
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM comparisons"), 1);
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM divergences"), 1);
  ASSERT_TRUE(write_comparisons(*db, one_log(), kVariants, "yellow", "test").ok());
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM comparisons"), 2);
}

TEST(ComparisonStore, AVersionTwoDatabaseGainsTheComparisonTablesWhenOpened) {
  testing::TempDir dir;
  const std::string path = dir.file("v2.db");
  {
    auto db = store::Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(
        db->exec("DROP TABLE divergences; DROP TABLE comparisons; PRAGMA user_version = 2;").ok());
  }
  auto db = store::Database::open(path);
  ASSERT_TRUE(db.ok()) << db.error().to_string();
  EXPECT_EQ(count(*db, "PRAGMA user_version"), analyzers::store::kSchemaVersion);
  ASSERT_TRUE(write_comparisons(*db, one_log(), kVariants, "both", "test").ok());
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM comparisons"), 1);
}

RolloutReport rollouts_of(const LogComparison& l) {
  RolloutReport r;
  r.settings = {3, 2.0, "drive", 1, 7};
  SpanRollouts s;
  s.log = 0;
  s.variant = 1;
  s.log_rank = 1;
  s.rank = 1;
  s.span = l.pairs[0].spans[0];
  s.baseline = {world::RolloutEnd::kLost, world::RolloutEnd::kKept, world::RolloutEnd::kOut};
  s.variant_ends = {world::RolloutEnd::kCompleted, world::RolloutEnd::kKept,
                    world::RolloutEnd::kTimeout};
  r.spans.push_back(s);
  return r;
}

TEST(ComparisonStore, WritesTheRolloutsBesideTheirSpanAndListsThem) {
  testing::TempDir dir;
  auto db = store::Database::open(dir.file("c.db"));
  ASSERT_TRUE(db.ok());
  const LogComparison log = one_log();
  const RolloutReport r = rollouts_of(log);
  ASSERT_TRUE(write_comparisons(*db, log, kVariants, "both", "test", &r, 0).ok());
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM rollouts"), 2);
  EXPECT_EQ(count(*db,
                  "SELECT COUNT(*) FROM rollouts r JOIN divergences d ON d.comparison_id = "
                  "r.comparison_id AND d.rank = r.span_rank"),
            2);
  EXPECT_EQ(count(*db, "SELECT lost FROM rollouts WHERE side = 'baseline'"), 1);
  EXPECT_EQ(count(*db, "SELECT completed + kept FROM rollouts WHERE side = 'variant'"), 2);
  auto t = stored_rollouts(*db, std::nullopt);
  ASSERT_TRUE(t.ok()) << t.error().to_string();
  ASSERT_EQ(t->rows.size(), 2u);
  EXPECT_EQ(std::get<std::string>(t->rows[0][4]), "baseline");
  // Compared again without rollouts: the comparison is replaced, its rollouts go with it.
  ASSERT_TRUE(write_comparisons(*db, log, kVariants, "both", "test").ok());
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM rollouts"), 0);
}

TEST(ComparisonStore, AVersionThreeDatabaseGainsTheRolloutsTableWhenOpened) {
  testing::TempDir dir;
  const std::string path = dir.file("v3.db");
  {
    auto db = store::Database::open(path);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(db->exec("DROP TABLE rollouts; PRAGMA user_version = 3;").ok());
    auto t = stored_rollouts(*db, std::nullopt);  // no table: no rows, no error
    ASSERT_TRUE(t.ok());
    EXPECT_TRUE(t->rows.empty());
  }
  auto db = store::Database::open(path);
  ASSERT_TRUE(db.ok()) << db.error().to_string();
  EXPECT_EQ(count(*db, "PRAGMA user_version"), analyzers::store::kSchemaVersion);
  const LogComparison log = one_log();
  const RolloutReport r = rollouts_of(log);
  ASSERT_TRUE(write_comparisons(*db, log, kVariants, "both", "test", &r, 0).ok());
  EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM rollouts"), 2);
}

}  // namespace
}  // namespace skillscope::analyzers
