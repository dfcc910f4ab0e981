#include <gtest/gtest.h>

#include <cmath>

#include "core/skills/alignment.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using testing::FrameBuilder;
using testing::robot_of;
using world::TeamColor;

TEST(PossessionThreat, OpponentCloserThanScaledOwnDistanceIsThreat) {
  // d_rho (1 + M_enter) = 0.2 * 1.5 = 0.3 > d_T = 0.29; d_T >= M_exit = 0.1.
  EXPECT_TRUE(possession_threat(0.2, 0.29, 0.5, 0.1));
}

TEST(PossessionThreat, OpponentFartherThanScaledOwnDistanceAndMExitIsNoThreat) {
  EXPECT_FALSE(possession_threat(0.2, 0.31, 0.5, 0.1));
}

TEST(PossessionThreat, ScaledDistanceEqualToOpponentDistanceIsNoThreat) {
  // eq. (2) is strict: d_rho + d_rho M_enter > d_T. 0.25 * (1 + 1) == 0.5 exactly.
  EXPECT_FALSE(possession_threat(0.25, 0.5, 1.0, 0.1));
  EXPECT_TRUE(possession_threat(0.25, std::nextafter(0.5, 0.0), 1.0, 0.1));
}

TEST(PossessionThreat, OpponentWithinMExitIsThreatWhateverOwnDistance) {
  EXPECT_TRUE(possession_threat(0.0, 0.49, 0.5, 0.5));
  EXPECT_FALSE(possession_threat(0.0, 0.5, 0.5, 0.5));  // d_T < M_exit is strict
}

TEST(PossessionThreat, UsesTheClosestOpponentOfTheOtherTeam) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0})
                     .yellow(0, {-0.1, 0})
                     .yellow(1, {0.05, 0})  // a teammate closer than anyone: not a threat
                     .blue(4, {2.0, 0})
                     .blue(5, {0.0, 0.9})
                     .build();
  const auto p = possession_threat(f, robot_of(f, TeamColor::kYellow, 0), {0, 0}, cfg);
  ASSERT_TRUE(p.d_t);
  EXPECT_NEAR(*p.d_t, 0.9, 1e-12);
  EXPECT_EQ(*p.opponent, 5u);
  EXPECT_NEAR(p.d_rho, 0.1, 1e-12);
  EXPECT_FALSE(p.threat);
}

TEST(PossessionThreat, NoOpponentsMeansNoThreat) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder({0, 0}).yellow(0, {-0.1, 0}).build();
  const auto p = possession_threat(f, f.robots[0], {0, 0}, cfg);
  EXPECT_FALSE(p.threat);
  EXPECT_FALSE(p.d_t);
}

TEST(Alignment, HeadingWithinAcosAAndBallWithinDIsAligned) {
  SkillsConfig cfg = SkillsConfig::defaults();
  world::RobotState rho;
  rho.pos = {0, 0};
  rho.heading = 0.05;  // cos 0.05 = 0.99875 > 0.996
  EXPECT_TRUE(alignment(rho, {0.095, 0}, {3, 0}, cfg).aligned);
  rho.heading = 0.1;  // cos 0.1 = 0.995 < 0.996
  EXPECT_FALSE(alignment(rho, {0.095, 0}, {3, 0}, cfg).aligned);
}

TEST(Alignment, BallBeyondDIsNotAligned) {
  SkillsConfig cfg = SkillsConfig::defaults();
  world::RobotState rho;
  const auto a = alignment(rho, {cfg.align_distance + 0.01, 0}, {3, 0}, cfg);
  EXPECT_FALSE(a.aligned);
  EXPECT_NEAR(a.cosine, 1.0, 1e-12);
}

}  // namespace
}  // namespace skillscope::skills
