// The placing robot's commands and the other robots' clearance during ball placement, and
// the crashes the referee calls.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/match/ball_placement.h"
#include "core/sim/match/crash_watch.h"

namespace skillscope::sim {
namespace {

PlacementMotion motion() {
  PlacementMotion m;
  m.hold_offset = 0.0965;
  m.carry_speed = 0.4;
  m.release_distance = 0.08;
  m.back_off = 0.25;
  return m;
}

world::RobotState robot_at(Eigen::Vector2d pos, double heading) {
  world::RobotState r;
  r.team = world::TeamColor::kBlue;
  r.id = 2;
  r.pos = pos;
  r.heading = heading;
  return r;
}

TEST(PlaceBall, ARobotAwayFromTheBallDrivesOntoItFacingItWithTheDribblerOn) {
  const auto c = place_ball(robot_at({0, 0}, 1.0), {1, 0}, {1, 2}, motion());
  EXPECT_TRUE(c.dribbler);
  EXPECT_EQ(c.label, "place");
  EXPECT_NEAR(c.target_pos.x(), 1 - 0.0965, 1e-9);
  EXPECT_NEAR(c.target_pos.y(), 0, 1e-9);
  EXPECT_NEAR(c.target_heading, 0, 1e-9);
  EXPECT_FALSE(c.max_speed);  // at full speed while far
}

TEST(PlaceBall, AHeldBallIsPushedAlongTheRobotsAxisToTheSpot) {
  // Ball on the dribbler of a robot facing +x; the spot lies ahead and a little to the side.
  const auto c = place_ball(robot_at({0, 0}, 0), {0.0965, 0}, {1.0965, 0.2}, motion());
  EXPECT_TRUE(c.dribbler);
  const Eigen::Vector2d axis = Eigen::Vector2d(1, 0.2).normalized();
  EXPECT_NEAR(c.target_heading, std::atan2(axis.y(), axis.x()), 1e-9);
  EXPECT_NEAR((c.target_pos - (Eigen::Vector2d(1.0965, 0.2) - axis * 0.0965)).norm(), 0, 1e-9);
  ASSERT_TRUE(c.max_speed);
  EXPECT_NEAR(*c.max_speed, 0.4, 1e-9);
}

TEST(PlaceBall, AHeldBallWithTheSpotBehindIsPulledBackFacingAway) {
  // Against a wall: the robot faces +x with the ball, the spot is 0.4 m behind it.
  const auto c = place_ball(robot_at({4.6, 1}, 0), {4.6965, 1}, {4.2965, 1}, motion());
  EXPECT_NEAR(c.target_heading, 0, 1e-9);  // keeps facing the wall, no turn
  EXPECT_NEAR(c.target_pos.x(), 4.2, 1e-9);
  EXPECT_NEAR(*c.max_speed, 0.4, 1e-9);
}

TEST(PlaceBall, NearTheSpotTheRobotSlowsAndOnItLetsGoAndBacksOff) {
  const auto slow = place_ball(robot_at({0, 0}, 0), {0.0965, 0}, {0.2465, 0}, motion());
  EXPECT_NEAR(*slow.max_speed, 0.15, 1e-9);
  const auto done = place_ball(robot_at({0, 0}, 0), {0.0965, 0}, {0.12, 0}, motion());
  EXPECT_FALSE(done.dribbler);
  EXPECT_NEAR(done.target_pos.x(), 0.0965 - 0.0965 - 0.25, 1e-9);
  EXPECT_NEAR(done.target_heading, 0, 1e-9);  // still facing the ball
}

TEST(ClearOfPlacement, ATargetNearTheWayToTheSpotMovesOutToTheClearance) {
  const Eigen::Vector2d ball(0, 0), spot(2, 0);
  const auto moved = clear_of_placement({1, 0.2}, ball, spot, 0.7);
  EXPECT_NEAR(moved.x(), 1, 1e-9);
  EXPECT_NEAR(moved.y(), 0.7, 1e-9);
  const auto beyond = clear_of_placement({-0.3, 0}, ball, spot, 0.7);  // behind the ball
  EXPECT_NEAR(beyond.x(), -0.7, 1e-9);
  const auto far = clear_of_placement({1, -1.5}, ball, spot, 0.7);
  EXPECT_NEAR(far.y(), -1.5, 1e-9);  // already clear: unchanged
  const auto on_line = clear_of_placement({1, 0}, ball, spot, 0.7);
  EXPECT_NEAR(std::abs(on_line.y()), 0.7, 1e-9);
}

world::WorldFrame two_robots(Eigen::Vector2d yellow_vel, Eigen::Vector2d blue_vel, double gap) {
  world::WorldFrame f;
  world::RobotState y;
  y.team = world::TeamColor::kYellow;
  y.id = 1;
  y.pos = {0, 0};
  y.vel = yellow_vel;
  world::RobotState b;
  b.team = world::TeamColor::kBlue;
  b.id = 4;
  b.pos = {gap, 0};
  b.vel = blue_vel;
  f.robots = {y, b};
  return f;
}

TEST(CrashWatch, OpponentsMeetingFasterThanTheLimitAreACrashOfTheFasterOne) {
  CrashWatch watch(0.09, 1.5, 1.0);
  const auto crashes = watch.update(10.0, two_robots({1.4, 0}, {-0.3, 0}, 0.185));
  ASSERT_EQ(crashes.size(), 1u);
  EXPECT_EQ(crashes[0].violator, (RobotId{world::TeamColor::kYellow, 1}));
  EXPECT_EQ(crashes[0].victim, (RobotId{world::TeamColor::kBlue, 4}));
  EXPECT_NEAR(crashes[0].speed, 1.7, 1e-9);
  EXPECT_NEAR(crashes[0].where.x(), 0.0925, 1e-9);
  // The same pair again within the cooldown: one crash, not one per frame.
  EXPECT_TRUE(watch.update(10.5, two_robots({1.4, 0}, {-0.3, 0}, 0.185)).empty());
  EXPECT_EQ(watch.update(11.2, two_robots({1.4, 0}, {-0.3, 0}, 0.185)).size(), 1u);
}

TEST(CrashWatch, SlowContactsAndRobotsApartAreNoCrash) {
  CrashWatch watch(0.09, 1.5, 1.0);
  EXPECT_TRUE(watch.update(1, two_robots({1.0, 0}, {-0.4, 0}, 0.185)).empty());  // 1.4 m/s
  EXPECT_TRUE(watch.update(2, two_robots({2.0, 0}, {-2.0, 0}, 0.5)).empty());    // not touching
  EXPECT_TRUE(watch.update(3, two_robots({-2.0, 0}, {2.0, 0}, 0.185)).empty());  // moving apart
  const auto blue = watch.update(4, two_robots({0, 0}, {-1.8, 0}, 0.185));
  ASSERT_EQ(blue.size(), 1u);
  EXPECT_EQ(blue[0].violator.team, world::TeamColor::kBlue);
}

}  // namespace
}  // namespace skillscope::sim
