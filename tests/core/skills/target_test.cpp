#include <gtest/gtest.h>

#include "core/skills/target.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using testing::FrameBuilder;
using testing::robot_of;
using world::TeamColor;

TEST(PlannerTargets, PicksTheOpenTeammateOverTheMarkedOne) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({-2, 0})
                     .yellow(0, {-2.095, 0})
                     .yellow(1, {0, 2})   // open
                     .yellow(2, {0, -2})  // marked: an opponent in the lane
                     .blue(7, {-1, -1})
                     .build();
  const auto t = PlannerTargets().target(f, robot_of(f, TeamColor::kYellow, 0), cfg);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, TargetKind::kPass);
  ASSERT_TRUE(t->receiver);
  EXPECT_EQ(*t->receiver, 1u);
  EXPECT_EQ(t->point, Vec2(0, 2));
}

TEST(PlannerTargets, ShootsWhenCloseToAnOpenGoal) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({3.2, 0}).yellow(0, {3.1, 0}).yellow(1, {-3, 2.5}).build();
  const auto t = PlannerTargets().target(f, f.robots[0], cfg);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, TargetKind::kShot);
  EXPECT_NEAR(t->point.x(), 4.5, 1e-9);
}

TEST(PlannerTargets, NeverPassesIntoTheOwnDefenceArea) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  // Yellow attacks +x; its only teammate is the keeper in front of its own goal.
  const auto f = FrameBuilder({-3.0, 0.5}).yellow(0, {-2.9, 0.5}).yellow(1, {-4.35, 0}).build();
  const auto t = PlannerTargets().target(f, robot_of(f, TeamColor::kYellow, 0), cfg);
  ASSERT_TRUE(t);
  EXPECT_NE(t->kind, TargetKind::kPass);
  EXPECT_FALSE(t->receiver);
}

TEST(HindsightTargets, GivesTheTargetOfTheCarriersNextKick) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0}, 60).yellow(0, {-0.1, 0}).build();
  std::vector<KickTarget> kicks = {
      {f.time - Duration::milliseconds(500), TeamColor::kYellow, 0, {9, 9}, std::nullopt},
      {f.time + Duration::milliseconds(800), TeamColor::kYellow, 0, {2, 1}, 4u},
      {f.time + Duration::milliseconds(1500), TeamColor::kYellow, 0, {4.6, 0.1}, std::nullopt},
  };
  HindsightTargets h(kicks, Duration::seconds(3));
  const auto t = h.target(f, f.robots[0], cfg);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->point, Vec2(2, 1));
  EXPECT_EQ(t->kind, TargetKind::kPass);
  EXPECT_EQ(*t->receiver, 4u);
}

TEST(HindsightTargets, KickIntoTheGoalMouthIsAShot) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0}, 60).yellow(0, {-0.1, 0}).build();
  HindsightTargets h({{f.time, TeamColor::kYellow, 0, {4.6, 0.1}, std::nullopt}},
                     Duration::seconds(3));
  const auto t = h.target(f, f.robots[0], cfg);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, TargetKind::kShot);
  // A missed shot ends beside the goal but is still a shot.
  KickTarget missed{f.time, TeamColor::kYellow, 0, {4.6, 1.2}, std::nullopt, true};
  const auto m = HindsightTargets({missed}, Duration::seconds(3)).target(f, f.robots[0], cfg);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->kind, TargetKind::kShot);
}

TEST(HindsightTargets, SomeoneElseKickingFirstOrTooLateMeansNoTarget) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0}, 60).yellow(0, {-0.1, 0}).blue(1, {0.2, 0}).build();
  HindsightTargets other(
      {{f.time + Duration::milliseconds(100), TeamColor::kBlue, 1, {-3, 0}, std::nullopt},
       {f.time + Duration::milliseconds(900), TeamColor::kYellow, 0, {2, 1}, std::nullopt}},
      Duration::seconds(3));
  EXPECT_FALSE(other.target(f, robot_of(f, TeamColor::kYellow, 0), cfg));
  HindsightTargets late(
      {{f.time + Duration::seconds(5), TeamColor::kYellow, 0, {2, 1}, std::nullopt}},
      Duration::seconds(3));
  EXPECT_FALSE(late.target(f, robot_of(f, TeamColor::kYellow, 0), cfg));
}

}  // namespace
}  // namespace skillscope::skills
