#include "analyzers/compare/shared_targets.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "tests/support/frame_builder.h"

namespace skillscope::analyzers {
namespace {

using testing::FrameBuilder;
using world::TeamColor;

// Counts its calls, and takes a while, so that two variants asking at once overlap.
class CountingTargets final : public skills::TargetProvider {
 public:
  std::optional<skills::Target> target(const world::WorldFrame& frame, const world::RobotState& rho,
                                       const skills::SkillsConfig& cfg) const override {
    ++calls;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    return skills::PlannerTargets().target(frame, rho, cfg);
  }
  mutable std::atomic<int> calls{0};
};

world::WorldFrame frame_at(std::uint64_t index) {
  auto f = FrameBuilder({0.5 * static_cast<double>(index % 5), 0})
               .yellow(0, {0.5 * static_cast<double>(index % 5) - 0.1, 0})
               .yellow(1, {-1, 2})
               .blue(3, {1, -1})
               .build();
  f.index = index;
  return f;
}

TEST(SharedTargets, TwoVariantsAskingAtOnceComputeEachTargetOnce) {
  const CountingTargets inner;
  const SharedTargets shared(inner, 2);
  const auto cfg = skills::SkillsConfig::defaults();
  constexpr int kFrames = 40;
  std::vector<world::WorldFrame> frames;
  for (int i = 0; i < kFrames; ++i) frames.push_back(frame_at(static_cast<std::uint64_t>(i)));
  std::vector<std::vector<std::optional<skills::Target>>> got(2);
  std::vector<std::thread> variants;
  for (int v = 0; v < 2; ++v) {
    variants.emplace_back([&, v] {
      for (const auto& f : frames) got[v].push_back(shared.target(f, f.robots[0], cfg));
    });
  }
  for (auto& t : variants) t.join();
  EXPECT_EQ(inner.calls.load(), kFrames);
  ASSERT_EQ(got[0].size(), got[1].size());
  for (std::size_t i = 0; i < got[0].size(); ++i) {
    ASSERT_TRUE(got[0][i] && got[1][i]);
    EXPECT_EQ(got[0][i]->point, got[1][i]->point) << "frame " << i;
  }
}

TEST(SharedTargets, AnEntryIsDroppedOnceEveryVariantHadIt) {
  const CountingTargets inner;
  const SharedTargets shared(inner, 2);
  const auto cfg = skills::SkillsConfig::defaults();
  const auto f = frame_at(7);
  (void)shared.target(f, f.robots[0], cfg);
  (void)shared.target(f, f.robots[0], cfg);
  EXPECT_EQ(inner.calls.load(), 1);
  (void)shared.target(f, f.robots[0], cfg);  // kept no longer: computed again
  EXPECT_EQ(inner.calls.load(), 2);
}

// `compare` shares the planner between variants that differ only in skills.sda: it holds
// while the planner reads no field of it.
TEST(SharedTargets, ThePlannersTargetDoesNotDependOnTheSdaPart) {
  auto a = skills::SkillsConfig::defaults();
  auto b = a;
  b.delta = 0.9;
  b.align_cos = 0.5;
  b.align_distance = 2.0;
  b.m_enter = 7.0;
  b.m_exit = 3.0;
  b.dribble_offensive_half_only = true;
  b.kick_only = true;
  const skills::PlannerTargets planner;
  for (std::uint64_t i = 0; i < 5; ++i) {
    const auto f = frame_at(i);
    const auto ta = planner.target(f, f.robots[0], a), tb = planner.target(f, f.robots[0], b);
    ASSERT_TRUE(ta && tb);
    EXPECT_EQ(ta->point, tb->point);
    EXPECT_EQ(ta->kind, tb->kind);
    EXPECT_EQ(ta->receiver, tb->receiver);
  }
}

}  // namespace
}  // namespace skillscope::analyzers
