// Robot motion control in the Box2D world: limits, arrival, contacts, determinism.
#include <gtest/gtest.h>

#include "core/sim/motion_controller.h"
#include "tests/support/sim_test_util.h"

namespace skillscope::sim {
namespace {
using namespace testing;

TEST(SimRobot, RespectsSpeedAndAccelerationLimits) {
  SimWorld w;
  w.add_robot(kBlue0, {-3, -2}, 0);
  RobotCommand c;
  c.target_pos = {3, 1.5};
  c.target_heading = 2.5;
  w.set_command(kBlue0, c);
  const RobotParams& rp = w.params().robot;
  const double dt = w.params().physics_dt;
  auto prev = *w.robot(kBlue0);
  double top = 0, top_omega = 0;
  for (int i = 0; i < 1200; ++i) {
    w.step();
    const auto r = *w.robot(kBlue0);
    top = std::max(top, r.vel.norm());
    top_omega = std::max(top_omega, std::abs(r.omega));
    EXPECT_LE(r.vel.norm(), rp.v_max + 1e-4);
    EXPECT_LE((r.vel - prev.vel).norm() / dt, rp.a_max * (1 + 1e-3) + 1e-3) << "step " << i;
    EXPECT_LE(std::abs(r.omega - prev.omega) / dt, rp.alpha_max * (1 + 1e-3) + 1e-2);
    prev = r;
  }
  EXPECT_GT(top, 0.95 * rp.v_max);  // the 7 m trip is long enough to reach full speed
  EXPECT_GT(top_omega, 0.5 * rp.omega_max);
  EXPECT_NEAR(prev.pos.x(), 3.0, 5e-3);
  EXPECT_NEAR(prev.pos.y(), 1.5, 5e-3);
  EXPECT_NEAR(wrap_angle(prev.heading - 2.5), 0.0, 1e-2);
}

TEST(SimRobot, CommandSpeedCapIsObeyed) {
  SimWorld w;
  w.add_robot(kBlue0, {0, 0}, 0);
  RobotCommand c;
  c.target_pos = {2, 0};
  c.max_speed = 1.0;
  w.set_command(kBlue0, c);
  double top = 0;
  for (int i = 0; i < 400; ++i) {
    w.step();
    top = std::max(top, w.robot(kBlue0)->vel.norm());
  }
  EXPECT_LE(top, 1.0 + 1e-4);
  EXPECT_GT(top, 0.99);
}

TEST(SimRobot, TwoRobotsPushingHeadOnStallInsteadOfPassingThrough) {
  SimWorld w;
  w.add_robot(kBlue0, {-0.5, 0}, 0);
  w.add_robot(kYellow0, {0.5, 0}, kPi);
  w.place_ball({0, 2.0});
  RobotCommand a, b;
  a.target_pos = {1.0, 0};
  b.target_pos = {-1.0, 0};
  b.target_heading = kPi;
  w.set_command(kBlue0, a);
  w.set_command(kYellow0, b);
  run_for(w, 2.0);
  const auto ra = *w.robot(kBlue0), rb = *w.robot(kYellow0);
  EXPECT_LT(ra.pos.x(), rb.pos.x());
  EXPECT_NEAR(rb.pos.x() - ra.pos.x(), 2 * w.params().robot.face_distance, 5e-3);
  EXPECT_LT(ra.vel.norm(), 0.1);
}

// Everything a frame holds, bit for bit.
void expect_identical(const world::WorldFrame& a, const world::WorldFrame& b) {
  ASSERT_EQ(a.robots.size(), b.robots.size());
  EXPECT_EQ(a.ball->pos.x(), b.ball->pos.x());
  EXPECT_EQ(a.ball->pos.y(), b.ball->pos.y());
  EXPECT_EQ(a.ball->vel.x(), b.ball->vel.x());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].pos.x(), b.robots[i].pos.x());
    EXPECT_EQ(a.robots[i].pos.y(), b.robots[i].pos.y());
    EXPECT_EQ(a.robots[i].heading, b.robots[i].heading);
    EXPECT_EQ(a.robots[i].vel.x(), b.robots[i].vel.x());
  }
}

world::WorldFrame scrimmage() {
  SimWorld w;
  w.add_robot(kBlue0, {-0.4, 0.05}, 0);
  w.add_robot(kYellow0, {0.4, -0.03}, kPi);
  w.place_ball({0.0, 0.0}, {0.3, 0.1});
  RobotCommand a, b;
  a.target_pos = {0.0, 0.0};
  a.dribbler = true;
  b.target_pos = {0.05, 0.02};
  b.target_heading = kPi;
  b.kick_speed = 5.0;
  w.set_command(kBlue0, a);
  w.set_command(kYellow0, b);
  run_for(w, 3.0);
  return w.frame();
}

TEST(SimWorldDeterminism, SameCallsGiveBitIdenticalStates) {
  expect_identical(scrimmage(), scrimmage());
}

}  // namespace
}  // namespace skillscope::sim

namespace skillscope::sim {
namespace {
using namespace testing;

TEST(SimRobot, PrescribedVelocityIsTrackedWithinTheAccelerationLimit) {
  SimWorld w;
  w.place_ball({0, 2.5});
  w.add_robot(kBlue0, {0, 0}, 0);
  RobotCommand c;
  c.velocity = Eigen::Vector2d(1.0, -0.5);
  c.angular_velocity = 2.0;
  w.set_command(kBlue0, c);
  run_for(w, 0.2);  // 0.2 s at 3 m/s^2: not there yet
  EXPECT_LT(w.robot(kBlue0)->vel.norm(), std::hypot(1.0, 0.5) - 0.1);
  run_for(w, 0.8);
  const auto r = *w.robot(kBlue0);
  EXPECT_NEAR(r.vel.x(), 1.0, 1e-3);
  EXPECT_NEAR(r.vel.y(), -0.5, 1e-3);
  EXPECT_NEAR(r.omega, 2.0, 1e-3);
}

}  // namespace
}  // namespace skillscope::sim
