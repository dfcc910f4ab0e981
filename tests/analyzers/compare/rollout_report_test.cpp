#include "analyzers/compare/rollout_report.h"

#include <gtest/gtest.h>

namespace skillscope::analyzers {
namespace {

using world::RolloutEnd;

TEST(RolloutTally, CountsEachEndAndCompletedOrKeptAsSuccess) {
  const RolloutTally t = tally({RolloutEnd::kCompleted, RolloutEnd::kKept, RolloutEnd::kLost,
                                RolloutEnd::kOut, RolloutEnd::kTimeout, RolloutEnd::kLost});
  EXPECT_EQ(t.n(), 6u);
  EXPECT_EQ(t.successes(), 2u);
  EXPECT_EQ(t.ends[static_cast<int>(RolloutEnd::kLost)], 2u);
  EXPECT_NEAR(t.rate(), 2.0 / 6.0, 1e-12);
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

TEST(RolloutTables, GiveEachSideAndThePairedDifferencePerSpanAndPooled) {
  ComparisonReport r;
  r.variants = {{"default", "h0"}, {"k.pbtxt", "h1"}};
  r.logs.resize(1);
  r.logs[0].log.path = "x.log";
  RolloutReport ro;
  ro.settings = {2, 3.0, "mix", 2, 1};
  for (std::size_t rank = 1; rank <= 2; ++rank) {
    SpanRollouts s;
    s.rank = rank;
    s.log_rank = rank;
    s.baseline = {RolloutEnd::kLost, RolloutEnd::kKept};
    s.variant_ends = {RolloutEnd::kKept, RolloutEnd::kKept};
    ro.spans.push_back(s);
  }
  const auto tables = rollout_tables(r, ro);
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].name, "rollouts");
  EXPECT_EQ(tables[0].rows.size(), 4u);  // 2 spans x 2 sides
  EXPECT_EQ(tables[1].name, "rollout_differences");
  ASSERT_EQ(tables[1].rows.size(), 3u);  // 2 spans, then pooled
  const auto& pooled = tables[1].rows.back();
  EXPECT_EQ(std::get<std::string>(pooled[2]), "all");
  EXPECT_EQ(std::get<std::int64_t>(pooled[3]), 4);
  EXPECT_NEAR(std::get<double>(pooled[6]), 0.5, 1e-12);
}

}  // namespace
}  // namespace skillscope::analyzers
