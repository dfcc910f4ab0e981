#include "analyzers/compare/comparison_reader.h"

#include <gtest/gtest.h>

#include "analyzers/compare/comparison_store.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers {
namespace {

using skills::Skill;

VariantDecision at(std::uint64_t index, Skill s, double e) {
  VariantDecision d;
  d.frame_index = index;
  d.t_rel = static_cast<double>(index) / 60.0;
  d.time = Timestamp::from_seconds(10 + d.t_rel);
  d.skill = s;
  d.branch = s == Skill::kKick ? skills::SdaBranch::kAligned : skills::SdaBranch::kLowSuccess;
  d.e = e;
  d.aligned = s == Skill::kKick;
  d.threat = index % 2 == 0;
  d.d_rho = 0.1;
  d.d_t = 0.4;
  return d;
}

// Two spans: frames 0-3 (DM against K) and 8-9 (K against nothing on the variant's side).
LogComparison one_log() {
  LogComparison l;
  l.log.path = "x.log";
  l.log.content_hash = "abc";
  std::vector<VariantDecision> base, var;
  for (std::uint64_t i = 0; i < 10; ++i) {
    base.push_back(at(i, i < 4 ? Skill::kDribbleMove : Skill::kKick, 0.05));
    if (i < 8) var.push_back(at(i, Skill::kKick, 0.07));
  }
  l.decisions = {10, 8};
  l.pairs = {compare_decisions(base, var, 0.1)};
  return l;
}

const std::vector<Variant> kVariants = {{"default", "h0"}, {"k.pbtxt", "h1"}};

class ComparisonReader : public ::testing::Test {
 protected:
  void SetUp() override {
    auto db = store::Database::open(dir_.file("c.db"));
    ASSERT_TRUE(db.ok());
    db_.emplace(std::move(*db));
    ASSERT_TRUE(write_comparisons(*db_, log_, kVariants, "both", "test").ok());
  }
  testing::TempDir dir_;
  std::optional<store::Database> db_;
  LogComparison log_ = one_log();
};

TEST_F(ComparisonReader, ReadsBackTheCountsAndSpansCompareWrote) {
  auto c = read_comparison(*db_, "abc", "h0", "h1", "both", Timestamp::from_seconds(10));
  ASSERT_TRUE(c.ok()) << c.error().to_string();
  ASSERT_TRUE(c->has_value());
  const auto& got = **c;
  const auto& want = log_.pairs[0];
  EXPECT_EQ(got.variant_name, "k.pbtxt");
  EXPECT_EQ(got.carrier_frames, want.carrier_frames);
  EXPECT_EQ(got.agree_frames, want.agree_frames);
  ASSERT_EQ(got.spans.size(), want.spans.size());
  ASSERT_EQ(got.spans.size(), 2u);
  for (std::size_t i = 0; i < got.spans.size(); ++i) {
    const auto& g = got.spans[i];
    const auto& w = want.spans[i];
    EXPECT_EQ(g.first_frame, w.first_frame);
    EXPECT_EQ(g.frames, w.frames);
    EXPECT_EQ(g.start, w.start);
    EXPECT_NEAR(g.t_start, w.t_start, 1e-9);  // the origin given is the decisions' origin
    EXPECT_EQ(g.baseline.has_value(), w.baseline.has_value());
    EXPECT_EQ(g.variant.has_value(), w.variant.has_value());
    if (g.baseline) {
      EXPECT_EQ(g.baseline->skill, w.baseline->skill);
      EXPECT_EQ(g.baseline->branch, w.baseline->branch);
      EXPECT_DOUBLE_EQ(g.baseline->e, w.baseline->e);
      EXPECT_EQ(g.baseline->aligned, w.baseline->aligned);
      EXPECT_EQ(g.baseline->threat, w.baseline->threat);
      EXPECT_EQ(g.baseline->d_t, w.baseline->d_t);
    }
    if (g.variant) {
      EXPECT_DOUBLE_EQ(g.variant->e, w.variant->e);
    }
  }
}

TEST_F(ComparisonReader, AnotherLogPairOrTeamHasNoComparison) {
  for (auto [log, b, v, team] :
       {std::tuple{"zzz", "h0", "h1", "both"}, std::tuple{"abc", "h1", "h0", "both"},
        std::tuple{"abc", "h0", "h1", "yellow"}}) {
    auto c = read_comparison(*db_, log, b, v, team, Timestamp{});
    ASSERT_TRUE(c.ok());
    EXPECT_FALSE(c->has_value()) << log << " " << b << " " << v << " " << team;
  }
}

TEST_F(ComparisonReader, AnUnknownStoredSkillNamesTheDatabaseRowAndColumn) {
  ASSERT_TRUE(db_->exec("UPDATE divergences SET variant_skill = 'XX' WHERE rank = 2").ok());
  auto c = read_comparison(*db_, "abc", "h0", "h1", "both", Timestamp{});
  ASSERT_FALSE(c.ok());
  const std::string text = c.error().to_string();
  EXPECT_NE(text.find("c.db"), std::string::npos) << text;
  EXPECT_NE(text.find("divergences row"), std::string::npos) << text;
  EXPECT_NE(text.find("variant_skill"), std::string::npos) << text;
  EXPECT_NE(text.find("'XX'"), std::string::npos) << text;
}

TEST_F(ComparisonReader, AnUnknownBranchOrTeamIsAnErrorToo) {
  ASSERT_TRUE(db_->exec("UPDATE divergences SET baseline_branch = 'sideways'").ok());
  auto c = read_comparison(*db_, "abc", "h0", "h1", "both", Timestamp{});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().to_string().find("baseline_branch"), std::string::npos);
  ASSERT_TRUE(db_->exec("UPDATE divergences SET baseline_branch = NULL, team = 'red'").ok());
  c = read_comparison(*db_, "abc", "h0", "h1", "both", Timestamp{});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().to_string().find("column team"), std::string::npos);
}

TEST(ComparisonReaderOld, ADatabaseWithoutComparisonTablesHasNone) {
  testing::TempDir dir;
  auto db = store::Database::open(dir.file("v2.db"));
  ASSERT_TRUE(db.ok());
  ASSERT_TRUE(db->exec("DROP TABLE divergences; DROP TABLE comparisons;").ok());
  auto c = read_comparison(*db, "abc", "h0", "h1", "both", Timestamp{});
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE(c->has_value());
}

}  // namespace
}  // namespace skillscope::analyzers
