#include "analyzers/replay/plot_series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "tests/analyzers/replay/replay_test_support.h"

namespace skillscope::replay {
namespace {

TEST(PlotSeries, EveryPointIsTheValueOfTheFrameAndDecisionShownAtItsTime) {
  auto session = ReplaySession::open(testing::sample_log(), testing::default_options());
  ASSERT_TRUE(session.ok());
  auto& s = **session;
  s.start();
  s.wait();
  const auto lanes = s.lanes();
  const PlotSeries p = sample_series(s, *lanes, 10, 40, 300);
  EXPECT_DOUBLE_EQ(p.t0, 10);
  EXPECT_DOUBLE_EQ(p.t1, 40);
  ASSERT_FALSE(p.ball_speed.empty());
  ASSERT_FALSE(p.e_yellow.empty() && p.e_blue.empty());
  world::WorldFrame f;
  for (const auto& [t, v] : p.ball_speed) {
    ASSERT_TRUE(s.frame(*s.index_at(t), f));
    EXPECT_DOUBLE_EQ(v, f.ball->vel.norm());
    EXPECT_GE(t, 10 - 0.1);
    EXPECT_LE(t, 40);
  }
  for (const Points* e : {&p.e_yellow, &p.e_blue}) {
    for (const auto& [t, v] : *e) {
      ASSERT_TRUE(s.frame(*s.index_at(t), f));
      const auto d = s.decision(f.index);
      ASSERT_TRUE(d);
      EXPECT_EQ(&p.e_yellow == e, d->team == world::TeamColor::kYellow);
      EXPECT_DOUBLE_EQ(v, d->decision.evaluation.e);
    }
  }
  EXPECT_EQ(p.d_rho.size(), p.e_yellow.size() + p.e_blue.size());
  for (const auto& [t, v] : p.possession) EXPECT_TRUE(v == 0 || v == 1 || v == -1);
}

TEST(PlotSeries, AnEmptyWindowMeansTheWholeLogAndTooFewSamplesGiveNothing) {
  auto session = ReplaySession::open(testing::sample_log(), testing::default_options());
  ASSERT_TRUE(session.ok());
  auto& s = **session;
  s.start();
  s.wait();
  const auto p = sample_series(s, *s.lanes(), 0, 0, 100);
  EXPECT_DOUBLE_EQ(p.t0, 0);
  EXPECT_DOUBLE_EQ(p.t1, s.t_rel(s.frame_count() - 1));
  EXPECT_LE(p.ball_speed.size(), 100u);
  EXPECT_TRUE(sample_series(s, *s.lanes(), 0, 10, 1).ball_speed.empty());
}

TEST(PlotSeries, TheYRangeFitsTheValuesWithAMarginAndAFloor) {
  const Points speed = {{0, 0.5}, {1, 2.5}, {2, 1.0}};
  const Points more = {{0, 3.5}};
  auto [a, b] = fit_y_range({&speed}, 0, 6, 0.5, 0);
  EXPECT_NEAR(a, 0.5 - 0.08 * 2.0, 1e-12);
  EXPECT_NEAR(b, 2.5 + 0.08 * 2.0, 1e-12);
  std::tie(a, b) = fit_y_range({&speed, &more, nullptr}, 0, 6, 0.5, 0);
  EXPECT_NEAR(b, 3.5 + 0.08 * 3.0, 1e-12);
  EXPECT_NEAR(a, 0.5 - 0.08 * 3.0, 1e-12);
  // Values near 0 do not take the axis below the floor.
  const Points low = {{0, 0.01}, {1, 1.0}};
  EXPECT_DOUBLE_EQ(fit_y_range({&low}, 0, 6, 0.5, 0).first, 0);
}

TEST(PlotSeries, AFlatOrEmptyWindowGetsTheMinimumSpanOrTheDefaultRange) {
  const Points flat = {{0, 2.0}, {1, 2.0}};
  const auto [a, b] = fit_y_range({&flat}, 0, 6, 0.5, 0);
  EXPECT_NEAR(b - a, 0.5 * 1.16, 1e-12);
  EXPECT_NEAR((a + b) / 2, 2.0, 1e-12);
  const Points none;
  EXPECT_EQ(fit_y_range({&none}, 0, 6, 0.5, 0), std::make_pair(0.0, 6.0));
  const Points bad = {{0, std::nan("")}};
  EXPECT_EQ(fit_y_range({&bad}, -1, 1, 0.5, -5), std::make_pair(-1.0, 1.0));
}

}  // namespace
}  // namespace skillscope::replay
