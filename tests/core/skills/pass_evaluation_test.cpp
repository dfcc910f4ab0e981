#include <gtest/gtest.h>

#include <cmath>

#include "core/motion/trajectory.h"
#include "core/skills/pass_evaluation.h"
#include "core/skills/rng.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using testing::FrameBuilder;
using world::TeamColor;

TEST(OpenAngle, NoBlockersLeavesTheWholeWindow) {
  const auto o = widest_open_angle({0, 0}, 0.3, 0.1, 5.0, {}, 0.1);
  EXPECT_NEAR(o.width, 0.2, 1e-12);
  EXPECT_NEAR(o.center, 0.3, 1e-12);
}

TEST(OpenAngle, BlockerInTheMiddleLeavesTheWiderSide) {
  // A blocker at 2 m, slightly left of the centre: the right part is wider.
  const double w = 0.1;
  const Vec2 b(2.0 * std::cos(0.03), 2.0 * std::sin(0.03));
  const auto o = widest_open_angle({0, 0}, 0.0, 0.2, 5.0, {b}, w);
  const double half = std::asin(w / 2.0);
  EXPECT_NEAR(o.width, (0.03 - half) + 0.2, 1e-9);
  EXPECT_LT(o.center, 0.0);
}

TEST(OpenAngle, BlockerBeyondTheTargetDoesNotBlock) {
  const auto o = widest_open_angle({0, 0}, 0.0, 0.1, 2.0, {{3.0, 0.0}}, 0.1);
  EXPECT_NEAR(o.width, 0.2, 1e-12);
}

TEST(PassEvaluation, EFallsAsAnOpponentMovesIntoThePassLane) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  double previous = 2.0;
  for (double y : {1.5, 0.8, 0.5, 0.3, 0.15, 0.0}) {
    const auto f =
        FrameBuilder({0, 0}).yellow(0, {-0.095, 0}).yellow(1, {3, 0}).blue(2, {1.5, y}).build();
    const double e = evaluate_pass(f, TeamColor::kYellow, {0, 0}, {3, 0}, cfg).e;
    EXPECT_LT(e, previous) << "opponent at y = " << y;
    previous = e;
  }
  EXPECT_LT(previous, 0.05);  // in the lane: hopeless
}

TEST(PassEvaluation, OpenPassOfMediumLengthIsNearlyCertain) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0}).yellow(1, {3, 0}).blue(2, {-3, 2}).build();
  const auto ev = evaluate_pass(f, TeamColor::kYellow, {0, 0}, {3, 0}, cfg);
  EXPECT_GT(ev.e, 0.95);
  EXPECT_GT(ev.e, 0.0);
  EXPECT_LE(ev.e, 1.0);
  EXPECT_NEAR(ev.distance, 3.0, 1e-12);
  ASSERT_TRUE(ev.intercept_margin);
  EXPECT_GT(*ev.intercept_margin, 0.5);
}

TEST(PassEvaluation, VeryLongAndVeryShortPassesArePenalised) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0}).build();
  const double mid = evaluate_pass(f, TeamColor::kYellow, {0, 0}, {3, 0}, cfg).e;
  EXPECT_LT(evaluate_pass(f, TeamColor::kYellow, {0, 0}, {0.2, 0}, cfg).e, 0.5 * mid);
  EXPECT_LT(evaluate_pass(f, TeamColor::kYellow, {-4, -2.8}, {4, 2.8}, cfg).e, 0.5 * mid);
}

TEST(PassEvaluation, FastOpponentHeadingForTheLaneLowersE) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto still = FrameBuilder({0, 0}).blue(2, {2.0, 0.8}).build();
  const auto running =
      FrameBuilder({0, 0}).robot(TeamColor::kBlue, 2, {2.0, 0.8}, 0, {0, -2.5}).build();
  const double e_still = evaluate_pass(still, TeamColor::kYellow, {0, 0}, {3, 0}, cfg).e;
  const double e_run = evaluate_pass(running, TeamColor::kYellow, {0, 0}, {3, 0}, cfg).e;
  EXPECT_LT(e_run, e_still);
}

TEST(ShotEvaluation, OpenGoalIsGoodAndKeeperOnTheLineHalvesTheCone) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto open = FrameBuilder({3.0, 0}).yellow(0, {2.9, 0}).build();
  const auto ev_open = evaluate_shot(open, TeamColor::kYellow, {3.0, 0}, cfg);
  EXPECT_GT(ev_open.e, 0.9);
  EXPECT_NEAR(ev_open.aim_point.x(), 4.5, 1e-9);
  const auto kept = FrameBuilder({3.0, 0}).yellow(0, {2.9, 0}).blue(0, {4.4, 0}).build();
  const auto ev_kept = evaluate_shot(kept, TeamColor::kYellow, {3.0, 0}, cfg);
  EXPECT_LT(ev_kept.open_angle, 0.5 * ev_open.open_angle);
  EXPECT_GT(std::abs(ev_kept.aim_point.y()), 0.1);  // aims beside the keeper
  EXPECT_LE(std::abs(ev_kept.aim_point.y()), 0.5);
}

TEST(AttackedGoal, RefereeHalfDecidesTheSide) {
  auto f = FrameBuilder().build();
  f.referee.blue_on_positive_half = true;
  EXPECT_EQ(attacked_goal_side(f, TeamColor::kBlue), -1);
  EXPECT_EQ(attacked_goal_side(f, TeamColor::kYellow), 1);
  f.referee.blue_on_positive_half = false;
  EXPECT_EQ(attacked_goal_side(f, TeamColor::kBlue), 1);
}

TEST(AttackedGoal, WithoutRefereeTheGoalkeeperDefendsItsHalf) {
  auto f = FrameBuilder().blue(0, {-4.3, 0}).blue(1, {2, 0}).blue(2, {3, 0}).build();
  f.referee.blue_on_positive_half.reset();
  f.referee.blue.goalkeeper = 0;
  EXPECT_EQ(attacked_goal_side(f, TeamColor::kBlue), 1);
}

}  // namespace
}  // namespace skillscope::skills

namespace skillscope::skills {
namespace {

TEST(InterceptionTime, FromRestIsTheBangBangTime) {
  const motion::Limits lim{3.0, 3.0};
  // 0.75 m from rest: triangular, 2 sqrt(d / a) = 1 s to stop there; passing through
  // is faster: sqrt(2 d / a) = 0.707 s.
  EXPECT_NEAR(interception_time({0, 0}, {0, 0}, {0.75, 0}, lim), std::sqrt(0.5), 1e-9);
}

TEST(InterceptionTime, RunningTowardThePointIsFasterThanRunningAway) {
  const motion::Limits lim{3.0, 3.0};
  const double toward = interception_time({0, 0}, {2, 0}, {1, 0}, lim);
  const double away = interception_time({0, 0}, {-2, 0}, {1, 0}, lim);
  EXPECT_LT(toward, 0.5);
  EXPECT_GT(away, toward + 1.0);
  // Cruising at v_max: 3 m at 3 m/s.
  EXPECT_NEAR(interception_time({0, 0}, {3, 0}, {3, 0}, lim), 1.0, 1e-9);
}

}  // namespace
}  // namespace skillscope::skills

namespace skillscope::skills {
namespace {

TEST(InterceptionTime, NeverExceedsTheBangBangTimeToRest) {
  const motion::Limits lim{3.0, 3.0};
  Rng rng(5);
  int strictly_faster = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p0(rng.uniform(-3, 3), rng.uniform(-3, 3)),
        target(rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Vec2 v0(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const double t = interception_time(p0, v0, target, lim);
    const double rest = motion::time_to_reach(p0, v0, target, lim);
    EXPECT_LE(t, rest + 1e-6) << p0.transpose() << " v " << v0.transpose() << " -> "
                              << target.transpose();
    if (t < rest - 0.05) ++strictly_faster;
  }
  EXPECT_GT(strictly_faster, 1000);  // not stopping saves time in most cases
}

TEST(InterceptionTime, SidewaysVelocityMustBeUndone) {
  const motion::Limits lim{3.0, 3.0};
  // 0.1 m ahead but drifting sideways at 3 m/s: at least 2 * 3 / 3 = 2 s.
  EXPECT_NEAR(interception_time({0, 0}, {0, 3}, {0.1, 0}, lim), 2.0, 1e-9);
}

}  // namespace
}  // namespace skillscope::skills

namespace skillscope::skills {
namespace {

// The keeper rule is the one of analyzers::FieldSides (core/world/field_sides.h): a keeper
// near the centre line says nothing, and the team's mean x decides.
TEST(AttackedGoal, KeeperNearTheCentreLineIsNoEvidence) {
  auto f = testing::FrameBuilder().blue(0, {1.0, 0}).blue(1, {-2, 0}).blue(2, {-3, 0}).build();
  f.referee.blue_on_positive_half.reset();
  f.referee.blue.goalkeeper = 0;
  EXPECT_EQ(attacked_goal_side(f, TeamColor::kBlue), 1);  // the team stands at negative x
}

}  // namespace
}  // namespace skillscope::skills
