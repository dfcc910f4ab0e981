// The simulated behaviours: lanes and ball approach, the taker's two modes, the teammate.
#include <gtest/gtest.h>

#include <vector>

#include "core/sim/ball_approach.h"
#include "core/sim/kick_policy.h"
#include "core/sim/taker_actor.h"
#include "core/sim/teammate_actor.h"
#include "tests/support/sim_test_util.h"

namespace skillscope::sim {
namespace {
using namespace testing;

TEST(LaneClearance, ObstacleOnTheLaneBlocksIt) {
  const std::vector<Eigen::Vector2d> obstacles = {{1.0, 0.0}};
  EXPECT_LT(lane_clearance({0, 0}, {2, 0}, obstacles, 0.11), 0.0);
}

TEST(LaneClearance, ObstacleBesideTheLaneLeavesItsAngularGap) {
  const std::vector<Eigen::Vector2d> obstacles = {{1.0, 0.5}};
  const double expected = std::atan2(0.5, 1.0) - std::asin(0.11 / std::hypot(1.0, 0.5));
  EXPECT_NEAR(lane_clearance({0, 0}, {2, 0}, obstacles, 0.11), expected, 1e-9);
}

TEST(LaneClearance, ObstaclesBeyondTheTargetOrBehindDoNotCount) {
  const std::vector<Eigen::Vector2d> obstacles = {{3.0, 0.0}, {-1.0, 0.0}};
  EXPECT_NEAR(lane_clearance({0, 0}, {2, 0}, obstacles, 0.11), kPi, 1e-12);
}

TEST(ApproachBall, RobotInFrontOfTheBallGoesAroundIt) {
  const SimParams sim;
  const Pose p = approach_ball({0.2, 0.0}, kPi, {0, 0}, {0, 0}, {1, 0}, sim, {});
  EXPECT_FALSE(p.aligned);
  EXPECT_GT(p.pos.norm(), 0.2);         // stays off the ball
  EXPECT_GT(std::abs(p.pos.y()), 0.1);  // moves around, not through
}

TEST(ApproachBall, LinedUpRobotDrivesIntoTheBall) {
  const SimParams sim;
  const Pose p = approach_ball({-0.2, 0.0}, 0.0, {0, 0}, {0, 0}, {1, 0}, sim, {});
  EXPECT_TRUE(p.aligned);
  EXPECT_TRUE(p.kick_ready);
  EXPECT_LT((p.pos - Eigen::Vector2d(-contact(sim) + 0.01, 0)).norm(), 1e-9);
}

TEST(Detour, PassesBesideARobotInTheWay) {
  const std::vector<Eigen::Vector2d> obstacles = {{1.0, 0.02}};
  const Eigen::Vector2d w = detour({0, 0}, {2, 0}, obstacles, 0.21);
  EXPECT_LT(w.y(), -0.2);
  EXPECT_EQ(detour({0, 0}, {2, 1}, obstacles, 0.21), Eigen::Vector2d(2, 1));
}

// Runs actors against each other in a world; returns the world after `seconds`.
struct Scene {
  SimWorld world;
  std::vector<std::pair<RobotId, Actor*>> cast;
  Random rng{7};
  void run(double seconds, Eigen::Vector2d target = {2, 0}) {
    const int steps = static_cast<int>(seconds / 0.01);
    for (int i = 0; i < steps; ++i) {
      const world::WorldFrame f = world.frame();
      for (auto& [ref, actor] : cast) {
        const auto self = *world.robot(ref);
        world.set_command(ref, actor->act({f, self, target, world.time(), rng}));
      }
      world.step();
      world.step();
    }
  }
};

TEST(TakerActor, DriveToBallTakesAFreeBallOnItsDribbler) {
  Scene s;
  s.world.add_robot(kYellow0, {1.0, 0.5}, 0);
  s.world.place_ball({0, 0});
  TakerActor t(TakerMode::kDriveToBall, s.world.params());
  s.cast = {{kYellow0, &t}};
  s.run(2.0);
  ASSERT_EQ(s.world.ball_on_dribbler().size(), 1u);
  EXPECT_EQ(s.world.ball_on_dribbler()[0], kYellow0);
}

// A still robot stands between the taker and the ball: drive-to-ball goes round it and
// takes the ball from the front; told to drive straight, it only shoves the robot along.
TEST(TakerActor, DriveToBallGoesRoundARobotBetweenItAndTheBall) {
  for (const bool around : {true, false}) {
    Scene s;
    s.world.add_robot(kBlue0, {0, 0}, 0);
    s.world.add_robot(kYellow0, {-0.7, 0.02}, 0);
    s.world.place_ball({0.1, 0});
    TakerParams p;
    p.drive_around_robots = around;
    TakerActor t(TakerMode::kDriveToBall, s.world.params(), p);
    s.cast = {{kYellow0, &t}};
    s.run(3.0);
    const auto on = s.world.ball_on_dribbler();
    const bool taken = on.size() == 1 && on[0] == kYellow0;
    EXPECT_EQ(taken, around) << (around ? "round" : "straight");
  }
}

TEST(TakerActor, ClearBallKicksTheBallOverTheNearestLine) {
  Scene s;
  s.world.add_robot(kYellow0, {0.5, 0.0}, kPi);
  s.world.add_robot(kBlue0, {-0.2, 2.0}, 0);  // a passive robot, away from the ball
  s.world.place_ball({0, 2.2});
  TakerActor t(TakerMode::kClearBall, s.world.params());
  s.cast = {{kYellow0, &t}};
  bool out = false;
  for (int i = 0; i < 40 && !out; ++i) {
    s.run(0.1);
    out = std::abs(s.world.ball().pos.y()) > s.world.field().width / 2;
  }
  EXPECT_TRUE(out);
  bool kicked = false;
  for (const auto& e : s.world.take_events()) kicked = kicked || e.kind == BallEventKind::kKick;
  EXPECT_TRUE(kicked);
}

TEST(TeammateActor, GetsOpenAwayFromATakerBlockingTheLane) {
  Scene s;
  s.world.add_robot(kBlue0, {1.5, 0.0}, kPi);    // rho2
  s.world.add_robot(kYellow0, {0.0, 0.0}, kPi);  // T, on the straight lane
  s.world.place_ball({-1.0, 0.0});
  TeammateActor mate(s.world.params());
  s.cast = {{kBlue0, &mate}};
  s.run(3.0);
  const auto r = *s.world.robot(kBlue0);
  const std::vector<Eigen::Vector2d> taker = {{0.0, 0.0}};
  EXPECT_GT(lane_clearance({-1, 0}, r.pos, taker, 0.1115), 0.2);
  EXPECT_GE(r.pos.x(), 0.5 - 1e-3);  // inside its area
  EXPECT_LE(std::abs(r.pos.y()), 1.5 + 1e-3);
}

TEST(TeammateActor, ReceivesAPassThatWouldMissIt) {
  Scene s;
  s.world.add_robot(kBlue0, {1.5, 0.3}, kPi);
  s.world.place_ball({-1.0, 0.0}, {3.0, 0.0});  // passes 0.3 m beside rho2
  TeammateActor mate(s.world.params());
  s.cast = {{kBlue0, &mate}};
  s.run(2.0);
  bool touched = false;
  for (const auto& e : s.world.take_events()) {
    const bool contact = e.kind == BallEventKind::kTouch || e.kind == BallEventKind::kDribbleStart;
    touched = touched || (contact && e.robot == kBlue0);
  }
  EXPECT_TRUE(touched);
  EXPECT_LT((s.world.ball().pos - s.world.robot(kBlue0)->pos).norm(), 0.15);
}

TEST(TeammateActor, TakesAPassCrossingJustBeyondTheEdgeOfItsArea) {
  Scene s;
  s.world.add_robot(kBlue0, {1.5, 1.4}, kPi);    // near the area's edge at y = 1.5
  s.world.place_ball({-1.0, 1.2}, {3.0, 0.17});  // crosses x = 1.5 at y = 1.7
  TeammateActor mate(s.world.params());
  s.cast = {{kBlue0, &mate}};
  s.run(2.0);
  bool touched = false;
  for (const auto& e : s.world.take_events()) {
    const bool contact = e.kind == BallEventKind::kTouch || e.kind == BallEventKind::kDribbleStart;
    touched = touched || (contact && e.robot == kBlue0);
  }
  EXPECT_TRUE(touched);
}

TEST(KickPolicy, KicksTowardTheTargetFromBehindTheBall) {
  Scene s;
  s.world.add_robot(kBlue0, {0.3, 0.2}, kPi);  // on the wrong side of the ball
  s.world.place_ball({0, 0});
  KickPolicy k(s.world.params());
  s.cast = {{kBlue0, &k}};
  s.run(3.0, {0.0, -2.5});
  bool kicked = false;
  for (const auto& e : s.world.take_events()) kicked = kicked || e.kind == BallEventKind::kKick;
  EXPECT_TRUE(kicked);
  EXPECT_LT(s.world.ball().pos.y(), -1.5);
  EXPECT_LT(std::abs(s.world.ball().pos.x()), 0.1);
}

}  // namespace
}  // namespace skillscope::sim
