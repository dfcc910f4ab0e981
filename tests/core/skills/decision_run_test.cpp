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

std::vector<DecisionRow> run(const std::vector<world::WorldFrame>& frames, bool commands,
                             bool streaming = false, unsigned jobs = 1,
                             std::vector<std::size_t>* read_when_emitted = nullptr) {
  std::size_t next = 0;
  FrameSource source = [&](world::WorldFrame& out) {
    if (next == frames.size()) return false;
    out = frames[next++];
    return true;
  };
  DecisionRunOptions opt;
  opt.commands = commands;
  opt.streaming = streaming;
  opt.jobs = jobs;
  opt.team = world::TeamColor::kYellow;  // the carrier of the blocked pass (blue's approaches)
  std::vector<DecisionRow> rows;
  run_decisions(source, PlannerTargets{}, SkillsConfig::defaults(), opt, [&](const DecisionRow& r) {
    rows.push_back(r);
    if (read_when_emitted) read_when_emitted->push_back(next);
  });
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

TEST(RunDecisions, StreamingGivesTheRowsOfTheBatchedRunEachAsSoonAsItsFrameIsRead) {
  auto cfg = SkillsConfig::defaults();
  ASSERT_LT(cfg.chunk_frames, 700u);
  const auto frames = blocked_pass(static_cast<int>(cfg.chunk_frames) + 50);  // two chunks
  const auto batched = run(frames, true, false, 2);
  std::vector<std::size_t> read;
  const auto streamed = run(frames, true, true, 1, &read);
  ASSERT_EQ(streamed.size(), batched.size());
  ASSERT_EQ(streamed.size(), frames.size());
  for (std::size_t i = 0; i < streamed.size(); ++i) {
    EXPECT_EQ(streamed[i].frame_index, batched[i].frame_index);
    EXPECT_EQ(streamed[i].decision.skill, batched[i].decision.skill);
    EXPECT_EQ(streamed[i].decision.evaluation.e, batched[i].decision.evaluation.e);
    ASSERT_EQ(streamed[i].command.path.size(), batched[i].command.path.size()) << i;
    for (std::size_t k = 0; k < streamed[i].command.path.size(); ++k)
      EXPECT_EQ(streamed[i].command.path[k], batched[i].command.path[k]);
    // Handed over before the next frame was read.
    EXPECT_EQ(read[i], i + 1) << i;
  }
}

}  // namespace
}  // namespace skillscope::skills
