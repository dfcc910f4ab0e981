// ThreatTracker: the possession threat P (eq. (2)) for each team's ball carrier, gathered
// into episodes, and the per-frame decision rows under --frames.
#include "analyzers/threat_tracker.h"

#include <gtest/gtest.h>

#include "tests/support/frame_builder.h"

namespace skillscope::testing {
namespace {

using analyzers::ThreatTracker;
using testing::carrier_pos;
using testing::FrameBuilder;
using world::TeamColor;

// Yellow 0 holds the ball at the origin; blue 1 stands `opponent_x` from it.
world::WorldFrame scene(std::uint64_t index, double opponent_x) {
  const auto cfg = skills::SkillsConfig::defaults();
  return FrameBuilder({0, 0}, index)
      .yellow(0, carrier_pos({0, 0}, 0.0, cfg), 0.0)
      .blue(1, {opponent_x, 0.0}, 3.14)
      .build();
}

std::vector<analyzers::ThreatEpisode> of_team(const std::vector<analyzers::ThreatEpisode>& all,
                                              TeamColor team) {
  std::vector<analyzers::ThreatEpisode> out;
  for (const auto& e : all) {
    if (e.carrier.team == team) out.push_back(e);
  }
  return out;
}

TEST(ThreatTracker, CloseOpponentMakesOneEpisodeForEachTeamsCarrier) {
  ThreatTracker tracker(skills::SkillsConfig::defaults(), false);
  for (std::uint64_t i = 1; i <= 3; ++i) tracker.update(scene(i, 0.3));
  tracker.finish();
  ASSERT_EQ(tracker.episodes().size(), 2u);
  const auto yellow = of_team(tracker.episodes(), TeamColor::kYellow);
  ASSERT_EQ(yellow.size(), 1u);
  EXPECT_EQ(yellow[0].carrier, (RobotId{TeamColor::kYellow, 0}));
  EXPECT_LT(yellow[0].start, yellow[0].end);
  EXPECT_NEAR(yellow[0].min_d_t, 0.3, 1e-9);
  // Blue 1, 0.3 m from the ball it goes for, is blue's carrier, and yellow 0 at the ball
  // threatens it.
  const auto blue = of_team(tracker.episodes(), TeamColor::kBlue);
  ASSERT_EQ(blue.size(), 1u);
  EXPECT_EQ(blue[0].carrier, (RobotId{TeamColor::kBlue, 1}));
  EXPECT_TRUE(tracker.decisions().empty());
}

TEST(ThreatTracker, DistantOpponentIsNoThreat) {
  ThreatTracker tracker(skills::SkillsConfig::defaults(), false);
  for (std::uint64_t i = 1; i <= 3; ++i) tracker.update(scene(i, 3.0));
  tracker.finish();
  EXPECT_TRUE(tracker.episodes().empty());
}

TEST(ThreatTracker, ThreatEndsWhenTheOpponentLeaves) {
  ThreatTracker tracker(skills::SkillsConfig::defaults(), false);
  tracker.update(scene(1, 0.3));
  tracker.update(scene(2, 3.0));
  tracker.update(scene(3, 0.3));
  tracker.finish();
  EXPECT_EQ(of_team(tracker.episodes(), TeamColor::kYellow).size(), 2u);
}

TEST(ThreatTracker, RecordingGivesADecisionRowForEveryCarrierFrame) {
  ThreatTracker tracker(skills::SkillsConfig::defaults(), true);
  for (std::uint64_t i = 1; i <= 4; ++i) tracker.update(scene(i, 3.0));
  tracker.finish();
  EXPECT_EQ(tracker.decisions().size(), 4u);
}

}  // namespace
}  // namespace skillscope::testing
