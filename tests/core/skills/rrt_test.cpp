#include <gtest/gtest.h>

#include "core/skills/rrt.h"
#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using testing::FrameBuilder;
using world::TeamColor;

// A field with 11 other robots placed at random (not on the start or the goal).
world::WorldFrame cluttered_field(std::uint64_t seed, Vec2& start, Vec2& goal) {
  Rng rng(seed);
  start = {rng.uniform(-4.0, 4.0), rng.uniform(-2.6, 2.6)};
  do {
    goal = {rng.uniform(-4.0, 4.0), rng.uniform(-2.6, 2.6)};
  } while ((goal - start).norm() < 2.0);
  FrameBuilder fb({start.x() + 0.095, start.y()});
  fb.yellow(0, start, 0);
  std::uint32_t placed = 0;
  while (placed < 11) {
    const Vec2 p(rng.uniform(-4.4, 4.4), rng.uniform(-2.9, 2.9));
    if ((p - start).norm() < 0.5 || (p - goal).norm() < 0.5) continue;
    fb.robot(placed < 5 ? TeamColor::kYellow : TeamColor::kBlue, 1 + placed, p);
    ++placed;
  }
  return fb.build();
}

void expect_valid_path(const RrtProblem& pr, const RrtResult& r) {
  Vec2 from = pr.start;
  for (const Vec2& p : r.path) {
    EXPECT_TRUE(pr.segment_free(from, p))
        << "segment " << from.transpose() << " -> " << p.transpose();
    EXPECT_TRUE(pr.in_bounds(p)) << p.transpose();
    from = p;
  }
}

TEST(Rrt, PathsAreCollisionFreeAndReachTheGoalOnClutteredFields) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  // 200 fields where the straight line from start to goal is blocked.
  constexpr int kFields = 200;
  int reached = 0, fields = 0;
  for (std::uint64_t seed = 0; fields < kFields; ++seed) {
    Vec2 start, goal;
    const auto f = cluttered_field(seed, start, goal);
    const RrtProblem pr = make_rrt_problem(f, f.robots.front(), goal, cfg);
    if (pr.segment_free(pr.start, pr.goal)) continue;
    ++fields;
    std::vector<Vec2> cache;
    Rng rng(seed * 7 + 1);
    const RrtResult r = plan_rrt(pr, cfg, cache, rng);
    ASSERT_FALSE(r.path.empty()) << "seed " << seed;
    EXPECT_GT(r.nodes, 1u);
    expect_valid_path(pr, r);
    if (r.reached) {
      ++reached;
      EXPECT_NEAR((r.path.back() - pr.goal).norm(), 0, 1e-12);
      EXPECT_FALSE(cache.empty());
    }
    EXPECT_LE(cache.size(), cfg.rrt_cache_size);
  }
  RecordProperty("reached", reached);
  EXPECT_GE(reached, kFields * 98 / 100);
}

TEST(Rrt, DirectLineIsUsedWhenFree) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder().yellow(0, {0, 0}).build();
  const RrtProblem pr = make_rrt_problem(f, f.robots[0], {2, 1}, cfg);
  std::vector<Vec2> cache;
  Rng rng(1);
  const RrtResult r = plan_rrt(pr, cfg, cache, rng);
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.nodes, 1u);
}

TEST(Rrt, GoalOutsideTheFieldIsClampedInside) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder().yellow(0, {0, 0}).build();
  const RrtProblem pr = make_rrt_problem(f, f.robots[0], {6, 0}, cfg);
  EXPECT_NEAR(pr.goal.x(), 4.5 - cfg.rrt_field_margin, 1e-12);
}

TEST(Rrt, GoalInsideARobotIsPushedOutOfIt) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder().yellow(0, {0, 0}).yellow(1, {2, 0}).build();
  const RrtProblem pr = make_rrt_problem(f, f.robots[0], {2, 0}, cfg);
  EXPECT_GE((pr.goal - Vec2(2, 0)).norm(), 2 * cfg.robot_radius + cfg.rrt_obstacle_margin);
  EXPECT_LT(pr.goal.x(), 2.0);  // on the side facing the start
}

TEST(Rrt, RobotTouchingAnOpponentCanStillLeave) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  const auto f = FrameBuilder().yellow(0, {0, 0}).blue(1, {0.17, 0}).build();
  const RrtProblem pr = make_rrt_problem(f, f.robots[0], {-2, 0}, cfg);
  EXPECT_TRUE(pr.obstacles.empty());
}

TEST(Rrt, WaypointCacheIsFilledByDetoursAndBounded) {
  SkillsConfig cfg = SkillsConfig::defaults();
  cfg.rrt_cache_size = 4;
  std::vector<Vec2> cache;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Vec2 start, goal;
    const auto f = cluttered_field(seed, start, goal);
    const RrtProblem pr = make_rrt_problem(f, f.robots.front(), goal, cfg);
    Rng rng(seed);
    (void)plan_rrt(pr, cfg, cache, rng);
    EXPECT_LE(cache.size(), 4u);
  }
  EXPECT_EQ(cache.size(), 4u);
}

TEST(Rrt, SameSeedGivesTheSamePathAndOtherSeedsDiffer) {
  const SkillsConfig cfg = SkillsConfig::defaults();
  Vec2 start, goal;
  std::uint64_t seed = 0;
  world::WorldFrame f;
  RrtProblem pr;
  // The first cluttered field where the direct line is blocked.
  for (;; ++seed) {
    f = cluttered_field(seed, start, goal);
    pr = make_rrt_problem(f, f.robots.front(), goal, cfg);
    if (!pr.segment_free(pr.start, pr.goal)) break;
  }
  auto plan = [&](std::uint64_t s) {
    std::vector<Vec2> cache;
    Rng rng(s);
    return plan_rrt(pr, cfg, cache, rng).path;
  };
  const auto a = plan(42), b = plan(42);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
  bool any_differs = false;
  for (std::uint64_t s = 43; s < 53 && !any_differs; ++s) {
    const auto c = plan(s);
    any_differs = c.size() != a.size() || !std::equal(a.begin(), a.end(), c.begin());
  }
  EXPECT_TRUE(any_differs);
}

}  // namespace
}  // namespace skillscope::skills
