#include "analyzers/compare/rollout_report.h"

#include <gtest/gtest.h>

namespace skillscope::analyzers {
namespace {

using world::RolloutEnd;

TEST(RolloutTally, CountsEachEndAndCompletedOrKeptAsSuccessLeavingTimeoutsOut) {
  const RolloutTally t = tally({RolloutEnd::kCompleted, RolloutEnd::kKept, RolloutEnd::kLost,
                                RolloutEnd::kOut, RolloutEnd::kTimeout, RolloutEnd::kLost});
  EXPECT_EQ(t.n(), 6u);
  EXPECT_EQ(t.counted(), 5u);  // a timeout counts no possession
  EXPECT_EQ(t.successes(), 2u);
  EXPECT_EQ(t.ends[static_cast<int>(RolloutEnd::kLost)], 2u);
  EXPECT_NEAR(t.rate(), 2.0 / 5.0, 1e-12);
  EXPECT_LT(t.ci().lo, t.rate());
  EXPECT_GT(t.ci().hi, t.rate());
}

TEST(PairedCounts, PairsRolloutKOfBothSides) {
  const PairedCounts c = paired_counts(
      {RolloutEnd::kKept, RolloutEnd::kKept, RolloutEnd::kLost, RolloutEnd::kLost},
      {RolloutEnd::kCompleted, RolloutEnd::kOut, RolloutEnd::kKept, RolloutEnd::kTimeout});
  EXPECT_EQ(c.both, 1u);
  EXPECT_EQ(c.baseline_only, 1u);
  EXPECT_EQ(c.variant_only, 1u);
  EXPECT_EQ(c.neither, 1u);
}

// Newcombe (1998), "Improved confidence intervals for the difference between binomial
// proportions based on paired data", Table II, example (a): 36 both, 12 and 2 discordant,
// 0 neither (n = 50): theta = 0.2, method 10 gives 0.0569 to 0.3404.
TEST(PairedDifference, MatchesNewcombesPublishedIntervals) {
  PairedCounts c;
  c.both = 36;
  c.variant_only = 12;
  c.baseline_only = 2;
  c.neither = 0;
  const PairedDifference d = paired_difference(c);
  EXPECT_NEAR(d.diff, 0.2, 1e-12);
  EXPECT_NEAR(d.ci.lo, 0.0569, 5e-4);
  EXPECT_NEAR(d.ci.hi, 0.3404, 5e-4);
}

TEST(PairedDifference, IsZeroWithTheFullRangeWithoutPairsAndSignedByTheVariant) {
  EXPECT_EQ(paired_difference(PairedCounts{}).n, 0u);
  EXPECT_EQ(paired_difference(PairedCounts{}).ci.lo, -1);
  PairedCounts worse;
  worse.baseline_only = 15;
  worse.neither = 5;
  const PairedDifference d = paired_difference(worse);
  EXPECT_NEAR(d.diff, -0.75, 1e-12);
  EXPECT_LT(d.ci.hi, 0);
  EXPECT_GE(d.ci.lo, -1);
}

PairedCounts span(std::uint64_t both, std::uint64_t base_only, std::uint64_t var_only,
                  std::uint64_t neither) {
  PairedCounts c;
  c.both = both;
  c.baseline_only = base_only;
  c.variant_only = var_only;
  c.neither = neither;
  return c;
}

TEST(PooledDifference, WidensToTheSpreadOfTheSpansWhenTheyDisagree) {
  // Span 1: d = +0.6 over 10 pairs; span 2: d = 0 over 10 pairs. Pooled d = 0.3; the
  // clustered variance is 2/1 * (0.25 * 0.09 + 0.25 * 0.09) = 0.09, so d +- 1.96 * 0.3.
  const auto d = pooled_difference({span(2, 0, 6, 2), span(5, 1, 1, 3)});
  EXPECT_NEAR(d.diff, 0.3, 1e-12);
  EXPECT_NEAR(d.ci.lo, 0.3 - kZ95 * 0.3, 1e-9);
  EXPECT_NEAR(d.ci.hi, 0.3 + kZ95 * 0.3, 1e-9);
  const auto independent = paired_difference(span(7, 1, 7, 5));
  EXPECT_GT(independent.ci.lo, d.ci.lo);  // counted as 20 independent pairs: narrower
}

TEST(PooledDifference, KeepsThePairedIntervalWhenTheSpansAgreeOrThereIsOne) {
  const PairedCounts a = span(5, 1, 3, 1);
  const auto same = pooled_difference({a, a, a});
  const auto all = paired_difference(span(15, 3, 9, 3));
  EXPECT_NEAR(same.diff, all.diff, 1e-12);
  EXPECT_NEAR(same.ci.lo, all.ci.lo, 1e-12);
  EXPECT_NEAR(same.ci.hi, all.ci.hi, 1e-12);
  const auto one = pooled_difference({a});
  EXPECT_NEAR(one.ci.lo, paired_difference(a).ci.lo, 1e-12);
  EXPECT_EQ(pooled_difference({}).n, 0u);
}

ClusterCounts cluster(double kept_b, double n_b, double kept_v, double n_v) {
  return {kept_b, n_b, kept_v, n_v};
}

// Newcombe (1998), "Interval estimation for the difference between independent
// proportions", Table II, example (a): 56/70 against 48/80, method 10: 0.0524 to 0.3339.
TEST(NewcombeUnpaired, MatchesNewcombesPublishedInterval) {
  const Interval ci = newcombe_unpaired(48, 80, 56, 70);
  EXPECT_NEAR(ci.lo, 0.0524, 5e-4);
  EXPECT_NEAR(ci.hi, 0.3339, 5e-4);
}

TEST(RatioDifference, PoolsTheRatiosAndWidensToTheSpreadOfThePossessions) {
  // Possession 1: baseline 2/10, variant 8/10; possession 2: 5/10 and 5/10. Rates 0.35 and
  // 0.65; e_1 = (8 - 6.5)/20 - (2 - 3.5)/20 = 0.15, e_2 = -0.15: var = 2 * 0.045 = 0.09.
  const auto d = ratio_difference({cluster(2, 10, 8, 10), cluster(5, 10, 5, 10)});
  ASSERT_TRUE(d.diff.has_value());
  EXPECT_NEAR(*d.diff, 0.3, 1e-12);
  EXPECT_NEAR(d.ci.lo, 0.3 - kZ95 * 0.3, 1e-9);
  EXPECT_NEAR(d.ci.hi, 0.3 + kZ95 * 0.3, 1e-9);
  const Interval independent = newcombe_unpaired(7, 20, 13, 20);
  EXPECT_GT(independent.lo, d.ci.lo);  // 40 independent rollouts would be narrower
}

TEST(RatioDifference, IsUndefinedWithoutCountedPossessionsAndNewcombesWithOne) {
  EXPECT_FALSE(ratio_difference({}).diff.has_value());
  EXPECT_FALSE(ratio_difference({cluster(0, 0, 3, 4)}).diff.has_value());
  const auto one = ratio_difference({cluster(48, 80, 56, 70)});
  EXPECT_NEAR(one.ci.lo, newcombe_unpaired(48, 80, 56, 70).lo, 1e-12);
}

TEST(KeptCounts, LeaveTimeoutsOutAndPassesCountTheKicksOnly) {
  SpanRollouts s;
  s.baseline = {RolloutEnd::kCompleted, RolloutEnd::kTimeout, RolloutEnd::kLost};
  s.baseline_flags.kicked = {1, 0, 1};
  s.variant_ends = {RolloutEnd::kKept, RolloutEnd::kKept, RolloutEnd::kOut};
  s.variant_flags.kicked = {0, 1, 1};
  const ClusterCounts k = kept_counts(s), p = pass_counts(s);
  EXPECT_EQ(k.den_b, 2);
  EXPECT_EQ(k.num_b, 1);
  EXPECT_EQ(k.den_v, 3);
  EXPECT_EQ(k.num_v, 2);
  EXPECT_EQ(p.den_b, 2);
  EXPECT_EQ(p.num_b, 1);
  EXPECT_EQ(p.den_v, 2);
  EXPECT_EQ(p.num_v, 0);
}

TEST(RolloutTables, GiveEachSideTheDifferencePerPossessionAndTheEstimate) {
  ComparisonReport r;
  r.variants = {{"default", "h0"}, {"k.pbtxt", "h1"}};
  r.logs.resize(1);
  r.logs[0].log.path = "x.log";
  RolloutReport ro;
  ro.settings = {2, 15.0, "play", 2, 1, 100};
  for (std::size_t rank = 1; rank <= 2; ++rank) {
    SpanRollouts s;
    s.rank = rank;
    s.log_rank = rank;
    s.baseline = {RolloutEnd::kLost, RolloutEnd::kKept};
    s.variant_ends = {RolloutEnd::kKept, RolloutEnd::kKept};
    ro.spans.push_back(s);
  }
  SpanRollouts unseen;
  unseen.rank = 3;
  unseen.not_started = "carrier not seen";
  ro.spans.push_back(unseen);
  ro.sampling.push_back({1, 3, 3, 30});
  const auto tables = rollout_tables(r, ro);
  ASSERT_EQ(tables.size(), 3u);
  EXPECT_EQ(tables[0].name, "rollouts");
  EXPECT_EQ(tables[0].rows.size(), 4u);  // 2 possessions x 2 sides
  EXPECT_EQ(tables[1].name, "rollout_differences");
  ASSERT_EQ(tables[1].rows.size(), 3u);  // 2 possessions, then pooled
  const auto& pooled = tables[1].rows.back();
  EXPECT_EQ(std::get<std::string>(pooled[2]), "all");
  EXPECT_NEAR(std::get<double>(pooled[7]), 0.5, 1e-12);
  ASSERT_EQ(tables[2].name, "rollout_estimate");
  ASSERT_EQ(tables[2].rows.size(), 1u);
  const auto& e = tables[2].rows[0];
  EXPECT_EQ(std::get<std::int64_t>(e[1]), 3);         // divergent possessions
  EXPECT_EQ(std::get<std::int64_t>(e[2]), 2);         // rolled out
  EXPECT_EQ(std::get<std::int64_t>(e[3]), 1);         // could not start: counted, not dropped
  EXPECT_NEAR(std::get<double>(e[5]), 0.1, 1e-12);    // 3 of the team's 30 possessions
  EXPECT_NEAR(std::get<double>(e[11]), 0.5, 1e-12);   // per divergent possession
  EXPECT_NEAR(std::get<double>(e[14]), 0.05, 1e-12);  // per possession of the team
}

}  // namespace
}  // namespace skillscope::analyzers
