#include <gtest/gtest.h>

#include "core/skills/ball_carrier.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using world::TeamColor;

TEST(BallCarrier, EachTeamHasItsOwnCarrier) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = testing::FrameBuilder({0, 0}).yellow(0, {-0.12, 0}).blue(1, {0.1, 0}).build();
  const auto blue = find_ball_carrier(f, cfg, TeamColor::kBlue);
  const auto yellow = find_ball_carrier(f, cfg, TeamColor::kYellow);
  ASSERT_TRUE(blue);
  ASSERT_TRUE(yellow);
  EXPECT_EQ(blue->robot->id, 1u);
  EXPECT_EQ(blue->claim, CarrierClaim::kHolds);
  EXPECT_EQ(yellow->robot->id, 0u);
}

TEST(BallCarrier, ARobotGoingForASlowBallWithinReachIsTheCarrier) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = testing::FrameBuilder({0, 0}).yellow(2, {-0.25, 0}).yellow(3, {1.0, 0}).build();
  const auto c = find_ball_carrier(f, cfg, TeamColor::kYellow);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->robot->id, 2u);
  EXPECT_EQ(c->claim, CarrierClaim::kApproaches);
  EXPECT_NEAR(c->distance, 0.25, 1e-12);
  EXPECT_FALSE(find_ball_carrier(f, cfg, TeamColor::kBlue));
}

TEST(BallCarrier, TheRobotPlacingTheBallForTheRefereeIsNoCarrier) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto f = testing::FrameBuilder({0, 0}).yellow(2, {-0.1, 0}).build();
  f.referee.known = true;
  f.referee.command = world::Command::kBallPlacementYellow;
  EXPECT_FALSE(find_ball_carrier(f, cfg, TeamColor::kYellow));
  f.referee.command = world::Command::kDirectFreeYellow;
  EXPECT_TRUE(find_ball_carrier(f, cfg, TeamColor::kYellow));
}

TEST(BallCarrier, NobodyBeyondReachCarries) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = testing::FrameBuilder({0, 0}).yellow(0, {cfg.carrier_reach + 0.01, 0}).build();
  EXPECT_FALSE(find_ball_carrier(f, cfg, TeamColor::kYellow));
}

TEST(BallCarrier, ABallInFlightIsCarriedOnlyByTheRobotHoldingIt) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  auto f = testing::FrameBuilder({0, 0}).yellow(0, {-0.3, 0}).blue(1, {0.14, 0}).build();
  f.ball->vel = {cfg.carrier_claim_ball_speed + 1.0, 0};
  EXPECT_FALSE(find_ball_carrier(f, cfg, TeamColor::kYellow));
  const auto blue = find_ball_carrier(f, cfg, TeamColor::kBlue);
  ASSERT_TRUE(blue);
  EXPECT_EQ(blue->claim, CarrierClaim::kHolds);
}

TEST(BallCarrier, TheCurrentCarrierKeepsTheRoleWithinTheHysteresis) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const double h = cfg.carrier_hysteresis;
  // Robot 4 is closer than robot 5, but by less than the hysteresis.
  const auto near_tie =
      testing::FrameBuilder({0, 0}).yellow(4, {-0.3, 0}).yellow(5, {0, 0.3 + 0.5 * h}).build();
  EXPECT_EQ(find_ball_carrier(near_tie, cfg, TeamColor::kYellow)->robot->id, 4u);
  EXPECT_EQ(find_ball_carrier(near_tie, cfg, TeamColor::kYellow, 5u)->robot->id, 5u);
  // By more than the hysteresis: the closer robot takes over.
  const auto clear =
      testing::FrameBuilder({0, 0}).yellow(4, {-0.2, 0}).yellow(5, {0, 0.2 + 1.5 * h}).build();
  EXPECT_EQ(find_ball_carrier(clear, cfg, TeamColor::kYellow, 5u)->robot->id, 4u);
  // A previous carrier that is no longer within reach does not keep it.
  const auto gone = testing::FrameBuilder({0, 0})
                        .yellow(4, {-0.45, 0})
                        .yellow(5, {0, cfg.carrier_reach + 0.02})
                        .build();
  EXPECT_EQ(find_ball_carrier(gone, cfg, TeamColor::kYellow, 5u)->robot->id, 4u);
}

TEST(CarrierTracker, DoesNotFlickerBetweenTwoRobotsAtAboutTheSameDistance) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  CarrierTracker tracker(cfg);
  for (std::uint64_t i = 1; i < 40; ++i) {
    const double wobble = (i % 2 ? 1 : -1) * 0.3 * cfg.carrier_hysteresis;
    const auto f = testing::FrameBuilder({0, 0}, i)
                       .yellow(1, {-0.3 + wobble, 0})
                       .yellow(2, {0, 0.3 + wobble})
                       .build();
    const auto c = tracker.update(f);
    ASSERT_TRUE(c[0]);
    EXPECT_EQ(c[0]->robot->id, 1u) << "frame " << i;  // frame 1: robot 1 is the closer
    EXPECT_FALSE(c[1]);
  }
}

TEST(CarrierTracker, ForgetsTheCarrierAtAChunkBoundary) {
  SkillsConfig cfg = SkillsConfig::defaults();
  cfg.chunk_frames = 10;
  CarrierTracker tracker(cfg);
  const double h = cfg.carrier_hysteresis;
  auto frame = [&](std::uint64_t i, double d1, double d2) {
    return testing::FrameBuilder({0, 0}, i).yellow(1, {-d1, 0}).yellow(2, {0, d2}).build();
  };
  EXPECT_EQ(tracker.update(frame(8, 0.3, 0.2))[0]->robot->id, 2u);
  EXPECT_EQ(tracker.update(frame(9, 0.3, 0.3 + 0.5 * h))[0]->robot->id, 2u);   // kept
  EXPECT_EQ(tracker.update(frame(10, 0.3, 0.3 + 0.5 * h))[0]->robot->id, 1u);  // fresh
}

TEST(BallCarrier, NoBallNoCarrier) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = testing::FrameBuilder({0, 0}).yellow(0, {-0.1, 0}).no_ball().build();
  EXPECT_FALSE(find_ball_carrier(f, cfg, TeamColor::kYellow));
}

}  // namespace
}  // namespace skillscope::skills
