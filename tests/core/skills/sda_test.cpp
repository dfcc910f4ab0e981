#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"
#include "core/skills/sda.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using testing::FrameBuilder;
using testing::robot_of;
using world::TeamColor;

TEST(SkillDecisionAlgorithm, LowSuccessProbabilityChoosesDribbleMove) {
  SdaBranch b;
  EXPECT_EQ(sda(0.05, true, true, 0.1, &b), Skill::kDribbleMove);
  EXPECT_EQ(b, SdaBranch::kLowSuccess);
  EXPECT_EQ(sda(0.05, false, false, 0.1), Skill::kDribbleMove);
}

TEST(SkillDecisionAlgorithm, SuccessEqualToDeltaStillChoosesDribbleMove) {
  EXPECT_EQ(sda(0.1, true, false, 0.1), Skill::kDribbleMove);  // E(pt) <= delta
  EXPECT_EQ(sda(std::nextafter(0.1, 1.0), true, false, 0.1), Skill::kKick);
}

TEST(SkillDecisionAlgorithm, AlignedWithGoodSuccessKicksEvenUnderThreat) {
  SdaBranch b;
  EXPECT_EQ(sda(0.8, true, true, 0.1, &b), Skill::kKick);
  EXPECT_EQ(b, SdaBranch::kAligned);
}

TEST(SkillDecisionAlgorithm, NotAlignedUnderThreatChoosesDribbleRotate) {
  SdaBranch b;
  EXPECT_EQ(sda(0.8, false, true, 0.1, &b), Skill::kDribbleRotate);
  EXPECT_EQ(b, SdaBranch::kThreat);
}

TEST(SkillDecisionAlgorithm, NotAlignedWithoutThreatAlignsWithoutDribbling) {
  SdaBranch b;
  EXPECT_EQ(sda(0.8, false, false, 0.1, &b), Skill::kAlignNonDribbling);
  EXPECT_EQ(b, SdaBranch::kNoThreat);
}

TEST(Decide, OpenPassWhileAlignedIsAKick) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0}).yellow(0, {-0.095, 0}, 0).yellow(1, {2.5, 0}).build();
  const auto& rho = robot_of(f, TeamColor::kYellow, 0);
  auto d = decide(f, rho, Target{{2.5, 0}, TargetKind::kPass, 1u}, cfg);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->skill, Skill::kKick);
  EXPECT_TRUE(d->alignment.aligned);
  EXPECT_FALSE(d->threat.threat);
  EXPECT_GT(d->evaluation.e, 0.9);
  EXPECT_FALSE(d->threat.d_t.has_value());
}

TEST(Decide, FacingAwayWithACloseOpponentIsDribbleRotate) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  // rho faces -y, the pass goes to +x, an opponent stands 0.35 m behind the ball.
  const auto f = FrameBuilder({0, 0})
                     .yellow(0, {0, 0.095}, -kPi / 2)
                     .yellow(1, {2.5, 0})
                     .blue(3, {-0.2, -0.3})
                     .build();
  const auto& rho = robot_of(f, TeamColor::kYellow, 0);
  auto d = decide(f, rho, Target{{2.5, 0}, TargetKind::kPass, 1u}, cfg);
  ASSERT_TRUE(d);
  EXPECT_GT(d->evaluation.e, cfg.delta);
  EXPECT_FALSE(d->alignment.aligned);
  EXPECT_TRUE(d->threat.threat);
  ASSERT_TRUE(d->threat.opponent);
  EXPECT_EQ(*d->threat.opponent, 3u);
  EXPECT_EQ(d->skill, Skill::kDribbleRotate);
}

TEST(Decide, BlockedPassUnderPressureIsDribbleMove) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0})
                     .yellow(0, {-0.095, 0}, 0)
                     .yellow(1, {2.5, 0})
                     .blue(3, {0.25, 0.0})
                     .build();
  const auto& rho = robot_of(f, TeamColor::kYellow, 0);
  auto d = decide(f, rho, Target{{2.5, 0}, TargetKind::kPass, 1u}, cfg);
  ASSERT_TRUE(d);
  EXPECT_LE(d->evaluation.e, cfg.delta);
  EXPECT_EQ(d->skill, Skill::kDribbleMove);
  EXPECT_EQ(d->branch, SdaBranch::kLowSuccess);
}

TEST(Decide, FrameWithoutBallHasNoDecision) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder().yellow(0, {0, 0}).no_ball().build();
  EXPECT_FALSE(decide(f, f.robots[0], Target{}, cfg));
}

// The blocked pass of BlockedPassUnderPressureIsDribbleMove, shifted along x by `dx`.
world::WorldFrame blocked_pass_at(double dx) {
  return FrameBuilder({dx, 0})
      .yellow(0, {dx - 0.095, 0}, 0)
      .yellow(1, {dx + 2.5, 0})
      .blue(3, {dx + 0.25, 0.0})
      .build();
}

TEST(Decide, OffensiveHalfRuleReplacesDribblingInOwnHalfByAlignNonDribbling) {
  SkillsConfig cfg = SkillsConfig::defaults();
  cfg.dribble_offensive_half_only = true;
  const auto f = blocked_pass_at(-1.0);  // yellow attacks +x: its own half
  auto d =
      decide(f, robot_of(f, TeamColor::kYellow, 0), Target{{1.5, 0}, TargetKind::kPass, 1u}, cfg);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->branch, SdaBranch::kLowSuccess);
  EXPECT_EQ(d->skill, Skill::kAlignNonDribbling);
  EXPECT_TRUE(d->restricted);
}

TEST(Decide, OffensiveHalfRuleKeepsDribblingInOffensiveHalf) {
  SkillsConfig cfg = SkillsConfig::defaults();
  cfg.dribble_offensive_half_only = true;
  const auto f = blocked_pass_at(1.0);
  auto d =
      decide(f, robot_of(f, TeamColor::kYellow, 0), Target{{3.5, 0}, TargetKind::kPass, 1u}, cfg);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->skill, Skill::kDribbleMove);
  EXPECT_FALSE(d->restricted);
}

TEST(Decide, KickOnlyChoosesKickWhereAlgorithmOneDribbles) {
  SkillsConfig cfg = SkillsConfig::defaults();
  cfg.kick_only = true;
  const auto f = blocked_pass_at(0.0);
  auto d =
      decide(f, robot_of(f, TeamColor::kYellow, 0), Target{{2.5, 0}, TargetKind::kPass, 1u}, cfg);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->branch, SdaBranch::kLowSuccess);
  EXPECT_EQ(d->skill, Skill::kKick);
  EXPECT_TRUE(d->restricted);
}

}  // namespace
}  // namespace skillscope::skills
