#include "core/motion/ball_model.h"

#include <gtest/gtest.h>

#include <utility>

namespace skillscope::motion {
namespace {

TEST(BallModel, SlidesUntilTheSwitchSpeedThenRolls) {
  const BallModel m;  // -3, -0.26, 0.64
  const double v0 = 5;
  const double t_slide = (1 - 0.64) * v0 / 3.0;
  EXPECT_NEAR(m.speed(v0, t_slide), 0.64 * v0, 1e-12);
  EXPECT_NEAR(m.speed(v0, t_slide / 2), v0 - 3.0 * t_slide / 2, 1e-12);
  EXPECT_NEAR(m.speed(v0, t_slide + 1), 0.64 * v0 - 0.26, 1e-12);
  EXPECT_NEAR(m.time_to_rest(v0), t_slide + 0.64 * v0 / 0.26, 1e-12);
  EXPECT_DOUBLE_EQ(m.speed(v0, 100), 0);
}

TEST(BallModel, DistanceToRestMatchesTheIntegratedDistance) {
  const BallModel m;
  for (double v0 : {0.5, 2.0, 6.5}) {
    EXPECT_NEAR(m.distance(v0, 1000), m.distance_to_rest(v0), 1e-12);
    const double d_slide = (v0 * v0 - 0.64 * 0.64 * v0 * v0) / 6.0;
    EXPECT_NEAR(m.distance_to_rest(v0), d_slide + 0.64 * 0.64 * v0 * v0 / 0.52, 1e-12);
  }
}

TEST(BallModel, TimeToDistanceInvertsDistance) {
  const BallModel m;
  for (double t : {0.05, 0.3, 1.0, 3.0}) {
    const double d = m.distance(4.0, t);
    auto back = m.time_to_distance(4.0, d);
    ASSERT_TRUE(back);
    EXPECT_NEAR(*back, t, 1e-9);
  }
  EXPECT_FALSE(m.time_to_distance(1.0, 10.0));
}

TEST(BallModel, KickSpeedLeavesTheWantedSpeedAtTheTarget) {
  const BallModel m;
  const double v0 = m.kick_speed_for(3.0, 1.0, 6.5);
  const auto t = m.time_to_distance(v0, 3.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(m.speed(v0, *t), 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(m.kick_speed_for(100.0, 1.0, 6.5), 6.5);  // out of reach: full power
}

TEST(BallModel, KickSpeedIsExactInTheSlidingAndTheRollingPhase) {
  const BallModel m;
  // 0.5 m at 3 m/s ends while the ball still slides; 4 m at 0.5 m/s while it rolls.
  for (auto [d, v_end] : {std::pair{0.5, 3.0}, std::pair{4.0, 0.5}, std::pair{2.0, 2.0},
                          std::pair{0.0, 1.5}, std::pair{7.0, 0.0}}) {
    const double v0 = m.kick_speed_for(d, v_end, 20.0);
    const auto t = m.time_to_distance(v0, d);
    ASSERT_TRUE(t) << d << " m at " << v_end << " m/s";
    EXPECT_NEAR(m.speed(v0, *t), v_end, 1e-9) << d << " m at " << v_end << " m/s";
    // The least such speed: slower, the ball is slower at d (or never gets there).
    const auto t_slower = m.time_to_distance(v0 - 1e-3, d);
    if (t_slower) EXPECT_LT(m.speed(v0 - 1e-3, *t_slower), v_end);
  }
  const double sliding = m.kick_speed_for(0.5, 3.0, 20.0);
  EXPECT_GE(3.0, m.k_switch * sliding);  // the first case above does end in the slide
  const double rolling = m.kick_speed_for(4.0, 0.5, 20.0);
  EXPECT_LT(0.5, m.k_switch * rolling);  // and the second in the roll
}

TEST(BallModel, KickSpeedForAStoppedArrivalReachesTheTargetAndRests) {
  const BallModel m;
  const double v0 = m.kick_speed_for(3.0, 0.0, 20.0);
  EXPECT_NEAR(m.distance_to_rest(v0), 3.0, 1e-9);
}

}  // namespace
}  // namespace skillscope::motion
