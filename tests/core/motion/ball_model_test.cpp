#include "core/motion/ball_model.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace skillscope::motion
