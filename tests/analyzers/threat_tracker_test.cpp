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

TEST(ThreatTracker, CloseOpponentMakesOneEpisodeForTheCarrier) {
  ThreatTracker tracker(skills::SkillsConfig::defaults(), false);
  for (std::uint64_t i = 1; i <= 3; ++i) tracker.update(scene(i, 0.3));
  tracker.finish();
  ASSERT_EQ(tracker.episodes().size(), 1u);
  const auto& ep = tracker.episodes()[0];
  EXPECT_EQ(ep.carrier, (RobotId{TeamColor::kYellow, 0}));
  EXPECT_LT(ep.start, ep.end);
  EXPECT_NEAR(ep.min_d_t, 0.3, 1e-9);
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
  EXPECT_EQ(tracker.episodes().size(), 2u);
}

TEST(ThreatTracker, RecordingGivesADecisionRowForEveryCarrierFrame) {
  ThreatTracker tracker(skills::SkillsConfig::defaults(), true);
  for (std::uint64_t i = 1; i <= 4; ++i) tracker.update(scene(i, 3.0));
  tracker.finish();
  EXPECT_EQ(tracker.decisions().size(), 4u);
}

}  // namespace
}  // namespace skillscope::testing
