// The ground truth of simulated matches: kick outcomes and the skill executed with the
// ball before each kick.
#include <gtest/gtest.h>

#include "core/sim/match/maneuver_tracker.h"
#include "core/sim/match/match_truth.h"

namespace skillscope::sim {
namespace {

using world::TeamColor;
const RobotId kBlue3{TeamColor::kBlue, 3};
const RobotId kYellowKeeper{TeamColor::kYellow, 0};

BallEvent event(double t, BallEventKind kind, RobotId who, double speed = 0) {
  return {t, kind, who, speed};
}

TEST(MatchTruth, ShotOnlyDeflectedByTheKeeperIntoTheGoalIsAGoal) {
  MatchTruth truth;
  truth.on_events({event(1.0, BallEventKind::kKick, kBlue3, 5)}, {3.0, 0});
  truth.on_events({event(1.3, BallEventKind::kTouch, kYellowKeeper)}, {4.4, 0.1});
  truth.on_calls({RefereeCall{1.4, RefereeCall::Kind::kGoal, TeamColor::kBlue, {4.55, 0.1}}});
  ASSERT_EQ(truth.kicks().size(), 1u);
  EXPECT_EQ(truth.kicks()[0].outcome, world::PassOutcome::kGoal);
  EXPECT_FALSE(truth.kicks()[0].receiver);
}

TEST(MatchTruth, KeeperTakingTheShotOntoItsDribblerIsAnInterception) {
  MatchTruth truth;
  truth.on_events({event(1.0, BallEventKind::kKick, kBlue3, 5)}, {3.0, 0});
  truth.on_events({event(1.3, BallEventKind::kDribbleStart, kYellowKeeper)}, {4.4, 0.1});
  truth.on_calls({RefereeCall{1.9, RefereeCall::Kind::kGoal, TeamColor::kBlue, {4.55, 0.1}}});
  EXPECT_EQ(truth.kicks()[0].outcome, world::PassOutcome::kIntercepted);
}

TEST(MatchTruth, KickIntoTheKickersOwnGoalIsAnOwnGoal) {
  MatchTruth truth;
  truth.on_events({event(1.0, BallEventKind::kKick, kBlue3, 3)}, {-3.5, 0});
  truth.on_calls({RefereeCall{1.5, RefereeCall::Kind::kGoal, TeamColor::kYellow, {-4.55, 0}}});
  EXPECT_EQ(truth.kicks()[0].outcome, world::PassOutcome::kOwnGoal);
}

world::WorldFrame frame_with(Eigen::Vector2d robot, Eigen::Vector2d ball,
                             Eigen::Vector2d ball_vel) {
  world::WorldFrame f;
  world::RobotState r;
  r.team = kBlue3.team;
  r.id = kBlue3.id;
  r.pos = robot;
  f.robots.push_back(r);
  f.ball = world::BallState{};
  f.ball->pos = ball;
  f.ball->vel = ball_vel;
  return f;
}

// Steps of 10 ms from t0 to t1 with the robot labelled `label`, holding the ball or not.
void steps(ManeuverTracker& m, double t0, double t1, const std::string& label, bool held,
           bool ball_near = true) {
  RobotCommand c;
  c.label = label;
  for (double t = t0; t < t1 - 1e-9; t += 0.01) {
    const auto f =
        frame_with({0, 0}, ball_near ? Eigen::Vector2d(0.11, 0) : Eigen::Vector2d(1.0, 0), {0, 0});
    m.on_step(t, 0.01, {{kBlue3, c}}, f,
              held ? std::vector<RobotId>{kBlue3} : std::vector<RobotId>{});
  }
}

TEST(ManeuverTracker, DrivingToALooseBallUnderASkillLabelThenKickingAtOnceIsK) {
  ManeuverTracker m;
  steps(m, 0.0, 1.5, "DR", false, false);  // the SDA chose D_R while the ball was a metre away
  steps(m, 1.5, 1.7, "DR", true);
  EXPECT_EQ(m.executed_before_kick(kBlue3, 1.7), "K");
}

TEST(ManeuverTracker, RotatingWithTheBallOnTheDribblerBeforeTheKickIsDR) {
  ManeuverTracker m;
  steps(m, 0.0, 0.2, "DM", true);
  steps(m, 0.2, 1.2, "DR", true);
  EXPECT_EQ(m.executed_before_kick(kBlue3, 1.2), "DR");
}

TEST(ManeuverTracker, AlignNonDribblingCountsWhileTheBallRestsNearby) {
  ManeuverTracker m;
  steps(m, 0.0, 0.8, "AnotD", false);  // near, not on the dribbler
  EXPECT_EQ(m.executed_before_kick(kBlue3, 0.8), "AnotD");
}

TEST(ManeuverTracker, KeeperClearanceIsNoBallSkill) {
  ManeuverTracker m;
  steps(m, 0.0, 0.5, "keeper", true);
  EXPECT_FALSE(m.executed_before_kick(kBlue3, 0.5));
}

}  // namespace
}  // namespace skillscope::sim
