#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/common/angles.h"
#include "core/skills/rrt.h"
#include "core/skills/skills.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using testing::carrier_pos;
using testing::FrameBuilder;
using world::TeamColor;

struct Carrier {
  world::WorldFrame frame;
  world::RobotState rho;
};

Carrier carrier_facing(double heading, FrameBuilder fb = FrameBuilder({0, 0})) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const Vec2 ball = fb.build().ball->pos;
  auto f = fb.yellow(0, carrier_pos(ball, heading, cfg), heading).build();
  return {f, testing::robot_of(f, TeamColor::kYellow, 0)};
}

TEST(DribbleMove, TurnBeyondAlphaRotatesInPlaceTowardP1) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] = carrier_facing(0);
  SkillState st;
  Rng rng(1);
  const auto c = dribble_move(f, rho, {0, 2.5}, cfg, st, rng);  // 90 deg to the left
  EXPECT_NEAR((c.target_location - rho.pos).norm(), 0, 1e-12);
  ASSERT_TRUE(c.angular_velocity);
  EXPECT_GT(*c.angular_velocity, 0);  // the short way: CCW
  EXPECT_NEAR(*c.angular_velocity, cfg.turn_in_place_omega, 1e-12);
  EXPECT_NEAR(c.target_angle, std::atan2(2.5 - rho.pos.y(), 0 - rho.pos.x()), 1e-9);
  EXPECT_TRUE(c.dribbler);
}

TEST(DribbleMove, TurningThreatOnTheShortSideMakesItTurnTheOtherWay) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] = carrier_facing(0, FrameBuilder({0, 0}).blue(5, {0.15, 0.3}));
  ASSERT_TRUE(turning_threat(f, rho, +1, cfg));
  ASSERT_FALSE(turning_threat(f, rho, -1, cfg));
  SkillState st;
  Rng rng(1);
  const auto c = dribble_move(f, rho, {0, 2.5}, cfg, st, rng);
  ASSERT_EQ(c.path.size(), 1u);  // the opponent is beside the way, not on it: P1 = pt
  ASSERT_TRUE(c.angular_velocity);
  EXPECT_LT(*c.angular_velocity, 0);  // CW, away from the opponent on the left
  EXPECT_NEAR((c.target_location - rho.pos).norm(), 0, 1e-12);
}

TEST(DribbleMove, AnInPlaceTurnKeepsItsDirectionWhenTheThreatGoesAway) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] = carrier_facing(0, FrameBuilder({0, 0}).blue(5, {0.15, 0.3}));
  SkillState st;
  Rng rng(1);
  const auto first = dribble_move(f, rho, {0, 2.5}, cfg, st, rng);
  ASSERT_TRUE(first.angular_velocity);
  ASSERT_LT(*first.angular_velocity, 0);  // the long way, away from the threat
  // Mid-turn the opponent is gone: the robot finishes the turn it began instead of
  // reversing (which, step after step, would leave it shaking in place).
  auto [g, rho2] = carrier_facing(0);
  const auto next = dribble_move(g, rho2, {0, 2.5}, cfg, st, rng);
  ASSERT_TRUE(next.angular_velocity);
  EXPECT_LT(*next.angular_velocity, 0);
  // A fresh state (a new maneuver) takes the short way again.
  SkillState fresh;
  const auto again = dribble_move(g, rho2, {0, 2.5}, cfg, fresh, rng);
  EXPECT_GT(*again.angular_velocity, 0);
}

TEST(DribbleMove, AnInPlaceTurnGoesOnInsideAlphaUntilTheHeadingReachesP1) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] = carrier_facing(0);
  Rng rng(1);
  const Vec2 target(2.5, 2.5 * std::tan(30 * kPi / 180));  // 30 deg left: inside alpha
  SkillState fresh;
  EXPECT_FALSE(dribble_move(f, rho, target, cfg, fresh, rng).angular_velocity);  // steps to P1
  SkillState turning;
  turning.turn_direction = +1;  // a CCW in-place turn under way
  const auto c = dribble_move(f, rho, target, cfg, turning, rng);
  ASSERT_TRUE(c.angular_velocity);
  EXPECT_GT(*c.angular_velocity, 0);
  EXPECT_NEAR((c.target_location - rho.pos).norm(), 0, 1e-12);
  // Past P1_angle (the turn went CW, P1 is to the left): the turn is over.
  SkillState past;
  past.turn_direction = -1;
  EXPECT_FALSE(dribble_move(f, rho, target, cfg, past, rng).angular_velocity);
  EXPECT_EQ(past.turn_direction, 0);
}

TEST(DribbleMove, ThreatsOnBothSidesKeepTheShortWay) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] =
      carrier_facing(0, FrameBuilder({0, 0}).blue(5, {0.15, 0.3}).blue(6, {0.15, -0.3}));
  SkillState st;
  Rng rng(1);
  const auto c = dribble_move(f, rho, {0, 2.5}, cfg, st, rng);
  ASSERT_EQ(c.path.size(), 1u);
  ASSERT_TRUE(c.angular_velocity);
  EXPECT_GT(*c.angular_velocity, 0);
}

TEST(DribbleMove, DistantOpponentIsNoTurningThreat) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] = carrier_facing(0, FrameBuilder({0, 0}).blue(5, {0.0, 0.8}));
  EXPECT_FALSE(turning_threat(f, rho, +1, cfg));
}

TEST(DribbleMove, SmallTurnStepsToP1TurningByGamma) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] = carrier_facing(0);
  SkillState st;
  Rng rng(1);
  const Vec2 target(3, 0.5);
  const auto c = dribble_move(f, rho, target, cfg, st, rng);
  ASSERT_FALSE(c.path.empty());
  EXPECT_NEAR((c.target_location - c.path.front()).norm(), 0, 1e-12);
  const double p1_angle =
      std::atan2(c.path.front().y() - rho.pos.y(), c.path.front().x() - rho.pos.x());
  EXPECT_LT(std::abs(p1_angle), cfg.alpha);
  EXPECT_NEAR(c.target_angle, p1_angle * cfg.gamma, 1e-9);  // turns toward P1, by gamma
  EXPECT_GT(c.target_angle, 0);
  EXPECT_FALSE(c.angular_velocity);
  // Pushing the ball at the dribbling speed, toward P1.
  ASSERT_TRUE(c.velocity);
  EXPECT_NEAR(c.velocity->norm(), cfg.dribble_limits.v_max, 1e-12);
  EXPECT_NEAR(std::atan2(c.velocity->y(), c.velocity->x()), p1_angle, 1e-12);
}

TEST(DribbleMove, WithinDMinOfP1RotatesInPlace) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] = carrier_facing(0);
  SkillState st;
  Rng rng(1);
  const Vec2 target = rho.pos + Vec2(0.0, 0.5 * cfg.d_min);
  const auto c = dribble_move(f, rho, target, cfg, st, rng);
  EXPECT_NEAR((c.target_location - rho.pos).norm(), 0, 1e-12);
}

TEST(DribbleMove, LostBallMeansAPathToTheBall) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  // Ball 1 m behind the robot with an opponent between them.
  auto f = FrameBuilder({-1, 0}).yellow(0, {0, 0}, 0).blue(3, {-0.5, 0.0}).build();
  const auto& rho = testing::robot_of(f, TeamColor::kYellow, 0);
  SkillState st;
  Rng rng(3);
  const auto c = dribble_move(f, rho, {3, 0}, cfg, st, rng);
  ASSERT_FALSE(c.path.empty());
  EXPECT_LT((c.path.back() - Vec2(-1, 0)).norm(),
            cfg.dribble_radius() + cfg.rrt_goal_tolerance + 1e-9);
  const RrtProblem pr = make_rrt_problem(f, rho, c.path.back(), cfg);
  Vec2 from = rho.pos;
  for (const Vec2& p : c.path) {
    EXPECT_TRUE(pr.segment_free(from, p));
    from = p;
  }
  EXPECT_NEAR(c.target_angle, kPi, 1e-9);  // faces the ball
  EXPECT_TRUE(c.dribbler);
}

TEST(DribbleMove, PathAvoidsOpponentsBetweenBallAndTarget) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto [f, rho] = carrier_facing(
      0, FrameBuilder({0, 0}).blue(1, {1.0, 0.0}).blue(2, {1.0, 0.4}).blue(3, {1.0, -0.4}));
  SkillState st;
  Rng rng(11);
  const auto c = dribble_move(f, rho, {2.5, 0}, cfg, st, rng);
  ASSERT_GE(c.path.size(), 2u);
  const RrtProblem pr = make_rrt_problem(f, rho, {2.5, 0}, cfg);
  Vec2 from = rho.pos;
  for (const Vec2& p : c.path) {
    EXPECT_TRUE(pr.segment_free(from, p));
    from = p;
  }
  EXPECT_NEAR((c.path.back() - Vec2(2.5, 0)).norm(), 0, 1e-9);
  EXPECT_FALSE(st.waypoint_cache.empty());  // ERRT remembers the detour
}

TEST(DribbleMove, NoBallHoldsPosition) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto f = FrameBuilder().yellow(0, {1, 1}, 0.3).no_ball().build();
  SkillState st;
  Rng rng(1);
  const auto c = dribble_move(f, f.robots[0], {3, 0}, cfg, st, rng);
  EXPECT_NEAR((c.target_location - Vec2(1, 1)).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(c.target_angle, 0.3);
  EXPECT_TRUE(c.path.empty());
}

}  // namespace
}  // namespace skillscope::skills
