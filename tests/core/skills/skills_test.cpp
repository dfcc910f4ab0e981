#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"
#include "core/skills/skills.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using testing::carrier_pos;
using testing::FrameBuilder;
using testing::robot_of;
using world::TeamColor;

constexpr double kDeg = kPi / 180.0;

TEST(DribbleHeadingOffset, MatchesEquation5) {
  // R = 0.095 m, omega = 4 rad/s, mu = 0.5: phi = atan(16 * 0.095 / 4.905) = 17.2 deg.
  const double phi = dribble_heading_offset(4.0, 0.095, 0.5, 9.81);
  EXPECT_NEAR(phi / kDeg, 17.2, 0.1);
  EXPECT_NEAR(std::tan(phi), 4.0 * 4.0 * 0.095 / (0.5 * 9.81), 1e-12);
  EXPECT_NEAR(dribble_heading_offset(0.0, 0.095, 0.5, 9.81), 0.0, 1e-15);
}

TEST(BallContact, BallOnTheDribblerIsHeldAndBehindIsLost) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  world::RobotState rho;
  EXPECT_FALSE(ball_contact(rho, {0.095, 0.0}, cfg).lost());
  EXPECT_TRUE(ball_contact(rho, {-0.095, 0.0}, cfg).lost());  // behind
  EXPECT_TRUE(ball_contact(rho, {0.3, 0.0}, cfg).lost());     // too far ahead
  EXPECT_TRUE(ball_contact(rho, {0.095, 0.06}, cfg).lost());  // off the dribbler's side
}

TEST(Kick, FacesTheTargetFromBehindTheBallAndKicksAtPassSpeed) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0}).yellow(0, {-0.095, 0}).build();
  const auto c = kick(f, f.robots[0], {0, 3}, cfg);
  EXPECT_NEAR(c.target_angle, kPi / 2, 1e-12);
  EXPECT_NEAR((c.target_location - Vec2(0, -cfg.dribble_radius())).norm(), 0, 1e-12);
  ASSERT_TRUE(c.kick_speed);
  EXPECT_GT(*c.kick_speed, cfg.receive_speed);
  EXPECT_LT(*c.kick_speed, cfg.max_kick_speed);
  // The ball arrives at about the receive speed.
  const auto t = cfg.ball_model.time_to_distance(*c.kick_speed, 3.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(cfg.ball_model.speed(*c.kick_speed, *t), cfg.receive_speed, 1e-3);
}

TEST(Kick, ShotOnGoalUsesMaximumSpeed) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({3, 0}).yellow(0, {2.9, 0}).build();
  const auto c = kick(f, f.robots[0], {4.5, 0.2}, cfg);
  ASSERT_TRUE(c.kick_speed);
  EXPECT_DOUBLE_EQ(*c.kick_speed, cfg.max_kick_speed);
}

TEST(AlignNonDribbling, GoesBehindTheBallAtRobotRadiusWithDribblerOff) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({1, 1}).yellow(0, {1.0, 0.7}).build();
  const auto c = align_non_dribbling(f, f.robots[0], {3, 1}, cfg);
  EXPECT_NEAR((c.target_location - Vec2(1 - cfg.robot_radius, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR(c.target_angle, 0.0, 1e-12);
  EXPECT_FALSE(c.dribbler);
  EXPECT_FALSE(c.kick_speed);
}

TEST(AlignNonDribbling, DrivesAroundTheBallWithoutTouchingIt) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  // Robot in front of the ball (between it and the target): it must go round.
  const auto f = FrameBuilder({0, 0}).yellow(0, {0.3, 0.0}, kPi).build();
  const auto c = align_non_dribbling(f, f.robots[0], {3, 0}, cfg);
  ASSERT_GE(c.path.size(), 3u);
  Vec2 from = f.robots[0].pos;
  for (std::size_t i = 0; i + 1 < c.path.size(); ++i) {
    EXPECT_GE(segment_distance(from, c.path[i], {0, 0}), cfg.robot_radius + cfg.ball_radius - 1e-9);
    from = c.path[i];
  }
  EXPECT_NEAR((c.path.back() - c.target_location).norm(), 0, 1e-12);
}

TEST(DribbleRotate, ApproachesTheClosestPointFacingTheBallWhenNotHeld) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({1, 0}).yellow(0, {1, -0.5}, 0).build();
  const auto c = dribble_rotate(f, f.robots[0], {3, 3}, cfg);
  EXPECT_NEAR((c.target_location - Vec2(1, -cfg.robot_radius)).norm(), 0, 1e-12);
  EXPECT_NEAR(c.target_angle, kPi / 2, 1e-12);
  EXPECT_TRUE(c.dribbler);
  EXPECT_FALSE(c.velocity);
}

TEST(DribbleRotate, RotatesAboutTheBallKeepingSEqualsOmegaR) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const double heading = -kPi / 2;
  const Vec2 ball(0.5, 0.5);
  const auto f = FrameBuilder(ball).yellow(0, carrier_pos(ball, heading, cfg), heading).build();
  const auto c = dribble_rotate(f, f.robots[0], {3, 0.5}, cfg);  // target at +x: turn CCW
  ASSERT_TRUE(c.velocity && c.angular_velocity);
  const double R = cfg.dribble_radius();
  EXPECT_NEAR(c.velocity->norm(), cfg.rotate_omega * R, 1e-12);  // s = omega R
  EXPECT_NEAR(*c.angular_velocity, cfg.rotate_omega, 1e-12);
  // Tangential: perpendicular to the ball-robot radius.
  EXPECT_NEAR(c.velocity->dot(f.robots[0].pos - ball), 0, 1e-12);
  // Heading leads the ball's bearing by phi of eq. (5), into the turn.
  const double phi = dribble_heading_offset(cfg.rotate_omega, R, cfg.mu, cfg.g);
  EXPECT_NEAR(wrap_angle(c.target_angle - heading), phi, 1e-9);
  // Every waypoint stays on the circle of radius R about the ball, ending behind it.
  for (const Vec2& p : c.path) EXPECT_NEAR((p - ball).norm(), R, 1e-9);
  EXPECT_NEAR((c.path.back() - Vec2(ball.x() - R, ball.y())).norm(), 0, 1e-9);
}

SkillsConfig forward_circle() {
  SkillsConfig cfg = SkillsConfig::defaults();
  cfg.rotate_speed = 1.0;
  return cfg;
}

TEST(DribbleRotate, WithARotateSpeedDrivesForwardRoundACircleKeepingSEqualsOmegaR) {
  const SkillsConfig cfg = forward_circle();
  const double heading = -kPi / 2;
  const Vec2 ball(0.5, 0.5);
  const auto f = FrameBuilder(ball).yellow(0, carrier_pos(ball, heading, cfg), heading).build();
  const auto c = dribble_rotate(f, f.robots[0], {3, 0.5}, cfg);  // target at +x: turn CCW
  ASSERT_TRUE(c.velocity && c.angular_velocity);
  // 90 deg to go: the full turn rate, at s = omega R.
  const double R = cfg.rotate_speed / cfg.rotate_omega;
  EXPECT_NEAR(c.velocity->norm(), cfg.rotate_speed, 1e-12);
  EXPECT_NEAR(*c.angular_velocity, cfg.rotate_omega, 1e-12);
  // Forward, with the heading turned inward of the motion (to the left) by phi of eq. (5).
  const double phi = dribble_heading_offset(cfg.rotate_omega, R, cfg.mu, cfg.g);
  EXPECT_NEAR(wrap_angle(heading - std::atan2(c.velocity->y(), c.velocity->x())), phi, 1e-9);
  EXPECT_GT(wrap_angle(c.target_angle - heading), 0);
  // The waypoints lie on the circle of radius R.
  ASSERT_FALSE(c.path.empty());
  const Vec2 centre = f.robots[0].pos + Vec2(-std::sin(heading - phi), std::cos(heading - phi)) * R;
  for (const Vec2& p : c.path) EXPECT_NEAR((p - centre).norm(), R, 1e-9);
}

TEST(DribbleRotate, WithARotateSpeedSlowsItsTurnIntoTheFinalHeading) {
  const SkillsConfig cfg = forward_circle();
  const double heading = -0.1;  // 5.7 deg to go
  const Vec2 ball(0, 0);
  const auto f = FrameBuilder(ball).yellow(0, carrier_pos(ball, heading, cfg), heading).build();
  const auto c = dribble_rotate(f, f.robots[0], {3, 0}, cfg);
  ASSERT_TRUE(c.velocity && c.angular_velocity);
  const double R = cfg.rotate_speed / cfg.rotate_omega;
  EXPECT_LT(*c.angular_velocity, cfg.rotate_omega);
  EXPECT_NEAR(c.velocity->norm(), *c.angular_velocity * R, 1e-12);
}

TEST(DribbleRotate, TurnsClockwiseWhenTheTargetIsToTheRight) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const double heading = kPi / 2;
  const Vec2 ball(0, 0);
  const auto f = FrameBuilder(ball).yellow(0, carrier_pos(ball, heading, cfg), heading).build();
  const auto c = dribble_rotate(f, f.robots[0], {3, 0}, cfg);
  ASSERT_TRUE(c.angular_velocity);
  EXPECT_LT(*c.angular_velocity, 0);
  EXPECT_LT(wrap_angle(c.target_angle - heading), 0);
}

TEST(DribbleRotate, AlignedBallStopsRotating) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const Vec2 ball(0, 0);
  const auto f = FrameBuilder(ball).yellow(0, carrier_pos(ball, 0, cfg), 0).build();
  const auto c = dribble_rotate(f, f.robots[0], {3, 0}, cfg);
  EXPECT_FALSE(c.angular_velocity);
  EXPECT_NEAR(c.target_angle, 0, 1e-12);
}

}  // namespace
}  // namespace skillscope::skills
