#include <gtest/gtest.h>

#include <set>

#include "core/skills/rng.h"

namespace skillscope::skills {
namespace {

using world::TeamColor;

TEST(Rng, SameSeedFrameAndRobotGiveTheSameDraws) {
  Rng a = Rng::for_robot(2015, 100, TeamColor::kBlue, 3);
  Rng b = Rng::for_robot(2015, 100, TeamColor::kBlue, 3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.bits(), b.bits());
}

TEST(Rng, DifferentFramesRobotsTeamsAndSeedsGetDifferentSeeds) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t frame = 0; frame < 50; ++frame) {
    for (std::uint32_t id = 0; id < 16; ++id) {
      seeds.insert(robot_seed(1, frame, TeamColor::kYellow, id));
      seeds.insert(robot_seed(1, frame, TeamColor::kBlue, id));
      seeds.insert(robot_seed(2, frame, TeamColor::kBlue, id));
    }
  }
  EXPECT_EQ(seeds.size(), 50u * 16u * 3u);
}

TEST(Rng, UniformIsInTheUnitIntervalAndPinnedToTheEngine) {
  Rng r(7);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
  // mt19937_64 is specified by the standard: its 10000th output for the default seed.
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ULL);
  Rng x(5489);
  EXPECT_EQ(x.uniform(), static_cast<double>(14514284786278117030ULL >> 11) * 0x1.0p-53);
}

TEST(Rng, BelowStaysInRange) {
  Rng r(9);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(r.below(7), 7u);
}

}  // namespace
}  // namespace skillscope::skills
