#include "core/skills/decision_run.h"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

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

// One job runs frames as they come; several cut them into chunks first: the rows (with
// the skills' commands, whose state starts afresh at every chunk) and the counts are the
// same, with or without a window that starts and ends inside a chunk.
TEST(RunDecisions, OneJobGivesTheRowsAndCountsOfSeveralForAnyWindow) {
  std::vector<world::WorldFrame> frames;
  for (int i = 0; i < 60; ++i) {
    const double x = 0.01 * i;  // the play moves, so that chunks do not repeat each other
    frames.push_back(FrameBuilder({x, 0}, static_cast<std::uint64_t>(i + 1))
                         .yellow(0, {x - 0.095, 0}, 0)
                         .yellow(1, {2.5, 0.1 * (i % 7)})
                         .blue(3, {x + 0.25, 0.02 * (i % 5)})
                         .build());
  }
  auto cfg = SkillsConfig::defaults();
  cfg.chunk_frames = 8;
  struct Window {
    std::optional<double> from_s, to_s;
  };
  for (const Window w : {Window{}, Window{0.3, {}}, Window{{}, 0.7}, Window{0.3, 0.7}}) {
    std::vector<std::vector<DecisionRow>> rows(2);
    std::vector<DecisionRunStats> stats(2);
    for (int k = 0; k < 2; ++k) {
      std::size_t next = 0;
      FrameSource source = [&](world::WorldFrame& out) {
        if (next == frames.size()) return false;
        out = frames[next++];
        return true;
      };
      DecisionRunOptions opt;
      opt.jobs = k == 0 ? 1 : 3;
      opt.from_s = w.from_s;
      opt.to_s = w.to_s;
      stats[k] = run_decisions(source, PlannerTargets{}, cfg, opt,
                               [&](const DecisionRow& r) { rows[k].push_back(r); });
    }
    SCOPED_TRACE(::testing::Message()
                 << "from " << w.from_s.value_or(-1) << " to " << w.to_s.value_or(-1));
    EXPECT_EQ(stats[0].frames, stats[1].frames);
    EXPECT_EQ(stats[0].carrier_frames, stats[1].carrier_frames);
    EXPECT_EQ(stats[0].rows, stats[1].rows);
    ASSERT_EQ(rows[0].size(), rows[1].size());
    ASSERT_FALSE(rows[0].empty());
    if (w.from_s) EXPECT_GE(rows[0].front().t_rel, *w.from_s);
    for (std::size_t i = 0; i < rows[0].size(); ++i) {
      const DecisionRow &a = rows[0][i], &b = rows[1][i];
      EXPECT_EQ(a.frame_index, b.frame_index);
      EXPECT_EQ(a.team, b.team);
      EXPECT_EQ(a.robot, b.robot);
      EXPECT_EQ(a.decision.skill, b.decision.skill);
      EXPECT_EQ(a.decision.evaluation.e, b.decision.evaluation.e);
      EXPECT_EQ(a.command.path, b.command.path);
      EXPECT_EQ(a.command.velocity, b.command.velocity);
    }
  }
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
