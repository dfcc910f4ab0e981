// The small Kalman filters on noise-free inputs: wrap-around, convergence, deceleration.
#include "core/common/angles.h"
#include "core/world/kalman_filters.h"

#include <gtest/gtest.h>

#include <cmath>

namespace skillscope::world {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(1000.0), std::remainder(1000.0, 2 * kPi), 1e-9);
}

TEST(AngleFilter, TurnsThroughPiTheShortWay) {
  AngleFilter f;
  f.reset(0, 3.0, 0.01, 10);
  // Turning at +2 rad/s: the measurements wrap from +pi to -pi.
  for (int i = 1; i <= 60; ++i) {
    const double t = i / 60.0;
    f.predict(t, 20);
    f.update(wrap_angle(3.0 + 2.0 * t), 0.01);
    EXPECT_GT(f.angle(), -kPi);
    EXPECT_LE(f.angle(), kPi);
  }
  EXPECT_NEAR(wrap_angle(f.angle() - (3.0 + 2.0)), 0.0, 1e-3);
  EXPECT_NEAR(f.omega(), 2.0, 0.05);
}

TEST(PlanarVelocityFilter, LearnsAConstantVelocity) {
  PlanarVelocityFilter f;
  f.reset(0, {0, 0}, 0.003, 2.0);
  for (int i = 1; i <= 30; ++i) {
    const double t = i / 60.0;
    f.predict(t, 4.0);
    f.update({1.5 * t, -0.5 * t}, 0.003);
  }
  EXPECT_NEAR(f.vel().x(), 1.5, 0.01);
  EXPECT_NEAR(f.vel().y(), -0.5, 0.01);
  EXPECT_NEAR(f.pos().x(), 0.75, 1e-3);
  EXPECT_LT(f.pos_variance(), 0.003 * 0.003);
}

TEST(PlanarAccelFilter, EstimatesAConstantDeceleration) {
  PlanarAccelFilter f;
  f.reset(0, {0, 0}, 0.003, 4.0, 1.5);
  const double v0 = 3.0, a = -0.7;
  for (int i = 1; i <= 120; ++i) {
    const double t = i / 60.0;
    f.predict(t, 1.0, 1.0);
    f.update({v0 * t + 0.5 * a * t * t, 0}, 0.003);
  }
  EXPECT_NEAR(f.vel().x(), v0 + a * 2.0, 0.02);
  EXPECT_NEAR(f.accel().x(), a, 0.1);
  // The Singer decay pulls the acceleration estimate a little toward zero.
  EXPECT_NEAR(f.predicted_pos(2.1).x(), v0 * 2.1 + 0.5 * a * 2.1 * 2.1, 3e-3);
}

TEST(PlanarAccelFilter, VelocityInflationFollowsAKickAtOnce) {
  PlanarAccelFilter f;
  f.reset(0, {0, 0}, 0.003, 0.1, 0.5);
  for (int i = 1; i <= 30; ++i) {
    f.predict(i / 60.0, 1.0, 1.0);
    f.update({0, 0}, 0.003);
  }
  // Kicked to 4 m/s right after t = 0.5.
  const double t = 31 / 60.0;
  f.predict(t, 1.0, 1.0);
  const Eigen::Vector2d z(4.0 / 60.0, 0);
  EXPECT_GT(f.nis(z, 0.003), 16.0);
  f.inflate_velocity(4.0, 1 / 60.0, 1.5);
  f.update(z, 0.003);
  EXPECT_NEAR(f.vel().x(), 4.0, 0.5);
}

}  // namespace
}  // namespace skillscope::world
