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

#include "core/skills/skills.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

// Yellow 0 holds the ball facing +x with a wall of opponents ahead: D_M needs the ERRT.
world::WorldFrame walled(std::uint64_t index) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  return testing::FrameBuilder({0, 0}, index)
      .yellow(0, testing::carrier_pos({0, 0}, 0, cfg), 0)
      .blue(1, {1.0, 0.0})
      .blue(2, {1.0, 0.4})
      .blue(3, {1.0, -0.4})
      .blue(4, {1.4, 0.8})
      .build();
}

std::vector<Vec2> dribble_move_path(std::uint64_t frame_index) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = walled(frame_index);
  SkillState state;
  Rng rng = Rng::for_robot(cfg.seed, f.index, f.robots[0].team, f.robots[0].id);
  return run_skill(Skill::kDribbleMove, f, f.robots[0], {3, 0}, cfg, state, rng).path;
}

TEST(SkillDeterminism, SameFrameAndSeedGiveTheSameCommand) {
  const auto a = dribble_move_path(17), b = dribble_move_path(17);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 2u);  // a real detour, not the direct line
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
}

TEST(SkillDeterminism, OtherFramesDrawOtherRandomTrees) {
  const auto a = dribble_move_path(17);
  int differing = 0;
  for (std::uint64_t f = 18; f < 28; ++f) {
    const auto b = dribble_move_path(f);
    if (b.size() != a.size() || !std::equal(a.begin(), a.end(), b.begin())) ++differing;
  }
  EXPECT_GE(differing, 5);
}

}  // namespace
}  // namespace skillscope::skills
