#include <gtest/gtest.h>

#include "core/skills/decision_run.h"
#include "tests/support/random_frames.h"

namespace skillscope::skills {
namespace {

using world::TeamColor;

TEST(BallCarrier, ClosestRobotWithinTheDistanceCarries) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = testing::FrameBuilder({0, 0}).yellow(0, {-0.12, 0}).blue(1, {0.1, 0}).build();
  const auto c = find_ball_carrier(f, cfg);
  ASSERT_TRUE(c);
  EXPECT_EQ((*c)->team, TeamColor::kBlue);
  const auto far = testing::FrameBuilder({0, 0}).yellow(0, {-0.3, 0}).build();
  EXPECT_FALSE(find_ball_carrier(far, cfg));
}

}  // namespace
}  // namespace skillscope::skills
