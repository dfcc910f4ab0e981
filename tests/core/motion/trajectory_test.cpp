#include "core/motion/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace skillscope::motion {
namespace {

TEST(Profile1D, FromRestShortMoveIsTriangular) {
  const auto p = plan_1d(0, 0, 1, 10, 2);
  EXPECT_NEAR(p.duration(), 2 * std::sqrt(1.0 / 2), 1e-12);
  EXPECT_NEAR(p.velocity(p.duration() / 2), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(p.position(p.duration()), 1, 1e-12);
}

TEST(Profile1D, LongMoveCruisesAtTheSpeedLimit) {
  const auto p = plan_1d(0, 0, 10, 2, 2);
  EXPECT_NEAR(p.duration(), 10.0 / 2 + 2.0 / 2, 1e-12);
  EXPECT_NEAR(p.velocity(3), 2, 1e-12);
  EXPECT_NEAR(p.position(p.duration()), 10, 1e-12);
}

TEST(Profile1D, MovingAwayFirstTurnsAround) {
  const auto p = plan_1d(0, -1, 1, 3, 2);
  EXPECT_NEAR(p.position(p.duration()), 1, 1e-12);
  EXPECT_LT(p.position(0.25), 0);  // still going the wrong way at first
  EXPECT_DOUBLE_EQ(p.velocity(p.duration() + 1), 0);
}

TEST(Profile1D, OvershootingTargetBrakesAndComesBack) {
  const auto p = plan_1d(0, 3, 0.5, 3, 3);  // stopping needs 1.5 m
  EXPECT_GT(p.position(1.0), 0.5);
  EXPECT_NEAR(p.position(p.duration()), 0.5, 1e-12);
}

TEST(Profile1D, RandomStartsEndAtRestOnTargetWithinLimits) {
  std::mt19937_64 rng(7);
  auto u = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 2000; ++i) {
    const double p0 = u(-5, 5), v0 = u(-4, 4), p1 = u(-5, 5), vmax = u(0.5, 3), amax = u(1, 5);
    const auto p = plan_1d(p0, v0, p1, vmax, amax);
    ASSERT_NEAR(p.position(p.duration()), p1, 1e-9) << i;
    ASSERT_NEAR(p.velocity(p.duration()), 0, 1e-9) << i;
    for (double t = 0; t < p.duration(); t += p.duration() / 50) {
      ASSERT_LE(std::abs(p.velocity(t)), std::max(vmax, std::abs(v0)) + 1e-9) << i;
    }
  }
}

TEST(Trajectory2D, AxesArriveTogetherAtTheTarget) {
  const Limits lim{3.0, 3.0};
  const auto t = plan_2d({0, 0}, {1, -0.5}, {2, 1}, lim);
  EXPECT_NEAR((t.position(t.duration()) - Eigen::Vector2d(2, 1)).norm(), 0, 1e-9);
  EXPECT_NEAR(t.velocity(t.duration()).norm(), 0, 1e-9);
  for (double s = 0; s < t.duration(); s += 0.01)
    EXPECT_LE(t.velocity(s).norm(),
              std::sqrt(9.0 + 1.25) + 1e-9);  // per-axis limits from the split
}

TEST(Trajectory2D, StraightMoveFromRestTakesTheOneAxisTime) {
  const Limits lim{2.0, 2.0};
  const double one_axis = plan_1d(0, 0, 3, 2.0, 2.0).duration();
  EXPECT_NEAR(time_to_reach({0, 0}, {0, 0}, {3, 0}, lim), one_axis, 1e-3);
  EXPECT_NEAR(time_to_reach({0, 0}, {0, 0}, {0, -3}, lim), one_axis, 1e-3);
}

TEST(Trajectory2D, DiagonalMoveIsNotFasterThanTheLimitsAllow) {
  const Limits lim{2.0, 2.0};
  const double d = std::sqrt(2.0) * 3;
  const double straight = plan_1d(0, 0, d, 2.0, 2.0).duration();
  EXPECT_GE(time_to_reach({0, 0}, {0, 0}, {3, 3}, lim), straight - 1e-6);
  EXPECT_NEAR(time_to_reach({0, 0}, {0, 0}, {3, 3}, lim), straight, 1e-3);
}

TEST(Trajectory2D, ZeroMoveTakesNoTime) {
  EXPECT_NEAR(time_to_reach({1, 1}, {0, 0}, {1, 1}, Limits{}), 0, 1e-12);
}

}  // namespace
}  // namespace skillscope::motion
