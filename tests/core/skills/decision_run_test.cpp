#include "core/skills/decision_run.h"

#include <gtest/gtest.h>

#include "tests/support/frame_builder.h"

namespace skillscope::skills {
namespace {

using testing::FrameBuilder;

// A blocked pass under pressure (D_M, whose ERRT makes a path) on `n` frames.
std::vector<world::WorldFrame> blocked_pass(int n) {
  std::vector<world::WorldFrame> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(FrameBuilder({0, 0}, static_cast<std::uint64_t>(i + 1))
                      .yellow(0, {-0.095, 0}, 0)
                      .yellow(1, {2.5, 0})
                      .blue(3, {0.25, 0.0})
                      .build());
  }
  return out;
}

std::vector<DecisionRow> run(const std::vector<world::WorldFrame>& frames, bool commands) {
  std::size_t next = 0;
  FrameSource source = [&](world::WorldFrame& out) {
    if (next == frames.size()) return false;
    out = frames[next++];
    return true;
  };
  DecisionRunOptions opt;
  opt.commands = commands;
  opt.team = world::TeamColor::kYellow;  // the carrier of the blocked pass (blue's approaches)
  std::vector<DecisionRow> rows;
  run_decisions(source, PlannerTargets{}, SkillsConfig::defaults(), opt,
                [&](const DecisionRow& r) { rows.push_back(r); });
  return rows;
}

TEST(RunDecisions, WithoutCommandsTheDecisionsAreTheSameAndNoSkillRuns) {
  const auto frames = blocked_pass(8);
  const auto full = run(frames, true), bare = run(frames, false);
  ASSERT_EQ(full.size(), 8u);
  ASSERT_EQ(bare.size(), full.size());
  for (std::size_t i = 0; i < full.size(); ++i) {
    EXPECT_EQ(bare[i].frame_index, full[i].frame_index);
    EXPECT_EQ(bare[i].decision.skill, full[i].decision.skill);
    EXPECT_EQ(bare[i].decision.branch, full[i].decision.branch);
    EXPECT_EQ(bare[i].decision.evaluation.e, full[i].decision.evaluation.e);
    EXPECT_TRUE(bare[i].command.path.empty());
    EXPECT_FALSE(bare[i].command.velocity);
  }
  EXPECT_EQ(full[0].decision.skill, Skill::kDribbleMove);
  EXPECT_FALSE(full[0].command.path.empty() && !full[0].command.velocity &&
               !full[0].command.angular_velocity);
}

}  // namespace
}  // namespace skillscope::skills
