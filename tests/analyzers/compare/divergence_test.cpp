#include "analyzers/compare/divergence.h"

#include <gtest/gtest.h>

#include "tests/support/frame_builder.h"

namespace skillscope::analyzers {
namespace {

using skills::Skill;
using world::TeamColor;

// One decision of yellow `robot` on frame `index` at 60 Hz.
VariantDecision at(std::uint64_t index, Skill s, std::uint32_t robot = 0) {
  VariantDecision d;
  d.frame_index = index;
  d.t_rel = static_cast<double>(index) / 60.0;
  d.time = Timestamp::from_seconds(100 + d.t_rel);
  d.team = TeamColor::kYellow;
  d.robot = robot;
  d.skill = s;
  return d;
}

std::vector<VariantDecision> run_of(std::uint64_t from, std::uint64_t to, Skill s,
                                    std::uint32_t robot = 0) {
  std::vector<VariantDecision> out;
  for (std::uint64_t i = from; i < to; ++i) out.push_back(at(i, s, robot));
  return out;
}

std::vector<VariantDecision> operator+(std::vector<VariantDecision> a,
                                       const std::vector<VariantDecision>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(CompareDecisions, IdenticalDecisionsAgreeEverywhereWithNoSpans) {
  const auto rows = run_of(0, 50, Skill::kKick) + run_of(50, 80, Skill::kDribbleRotate);
  const auto c = compare_decisions(rows, rows, 0.1);
  EXPECT_EQ(c.carrier_frames, 80u);
  EXPECT_EQ(c.agree_frames, 80u);
  EXPECT_DOUBLE_EQ(c.agreement(), 1.0);
  EXPECT_TRUE(c.spans.empty());
  EXPECT_EQ(c.confusion[0][0], 50u);
  EXPECT_EQ(c.confusion[2][2], 30u);
}

TEST(CompareDecisions, ConsecutiveDifferingFramesMergeIntoOneSpanWithBothSkillsAtItsStart) {
  const auto base = run_of(0, 10, Skill::kKick) + run_of(10, 30, Skill::kDribbleMove) +
                    run_of(30, 40, Skill::kKick);
  const auto var = run_of(0, 40, Skill::kKick);
  const auto c = compare_decisions(base, var, 0.1);
  ASSERT_EQ(c.spans.size(), 1u);
  const auto& s = c.spans[0];
  EXPECT_EQ(s.first_frame, 10u);
  EXPECT_EQ(s.last_frame, 29u);
  EXPECT_EQ(s.frames, 20u);
  ASSERT_TRUE(s.baseline && s.variant);
  EXPECT_EQ(s.baseline->skill, Skill::kDribbleMove);
  EXPECT_EQ(s.variant->skill, Skill::kKick);
  EXPECT_EQ(c.confusion[static_cast<int>(Skill::kDribbleMove)][static_cast<int>(Skill::kKick)],
            20u);
  EXPECT_DOUBLE_EQ(c.agreement(), 20.0 / 40.0);
}

TEST(CompareDecisions, AnAgreeingFrameSplitsSpansAndTheLongestComesFirst) {
  const auto base = run_of(0, 5, Skill::kDribbleMove) + run_of(5, 6, Skill::kKick) +
                    run_of(6, 20, Skill::kDribbleMove);
  const auto var = run_of(0, 20, Skill::kKick);
  const auto c = compare_decisions(base, var, 10.0);
  ASSERT_EQ(c.spans.size(), 2u);
  EXPECT_EQ(c.spans[0].first_frame, 6u);
  EXPECT_EQ(c.spans[0].frames, 14u);
  EXPECT_EQ(c.spans[1].first_frame, 0u);
}

TEST(CompareDecisions, AGapLongerThanTheMergeGapSplitsASpan) {
  const auto base = run_of(0, 5, Skill::kDribbleMove) + run_of(30, 35, Skill::kDribbleMove);
  const auto var = run_of(0, 5, Skill::kKick) + run_of(30, 35, Skill::kKick);
  EXPECT_EQ(compare_decisions(base, var, 0.1).spans.size(), 2u);  // 25 frames apart: 0.42 s
  EXPECT_EQ(compare_decisions(base, var, 1.0).spans.size(), 1u);
}

TEST(CompareDecisions, AFrameOnlyOneSideDecidedCountsAsNoneAndDiverges) {
  const auto base = run_of(0, 10, Skill::kKick);
  const auto var = run_of(0, 5, Skill::kKick);
  const auto c = compare_decisions(base, var, 0.1);
  EXPECT_EQ(c.carrier_frames, 10u);
  EXPECT_EQ(c.both_frames, 5u);
  EXPECT_EQ(c.confusion[0][kNoChoice], 5u);
  ASSERT_EQ(c.spans.size(), 1u);
  EXPECT_FALSE(c.spans[0].variant);
}

TEST(CompareDecisions, SpansOfTwoCarriersAreKeptApart) {
  const auto base = run_of(0, 10, Skill::kDribbleMove, 1) + run_of(10, 20, Skill::kDribbleMove, 2);
  const auto var = run_of(0, 10, Skill::kKick, 1) + run_of(10, 20, Skill::kKick, 2);
  const auto c = compare_decisions(base, var, 1.0);
  ASSERT_EQ(c.spans.size(), 2u);
  EXPECT_NE(c.spans[0].robot, c.spans[1].robot);
}

TEST(CompareDecisions, AddPoolsCountsAndKeepsSpansLongestFirst) {
  auto a = compare_decisions(run_of(0, 5, Skill::kDribbleMove), run_of(0, 5, Skill::kKick), 0.1);
  const auto b =
      compare_decisions(run_of(0, 9, Skill::kDribbleMove), run_of(0, 9, Skill::kKick), 0.1);
  a.add(b);
  EXPECT_EQ(a.carrier_frames, 14u);
  ASSERT_EQ(a.spans.size(), 2u);
  EXPECT_EQ(a.spans[0].frames, 9u);
}

// A blocked pass under pressure: Algorithm 1 picks D_M for yellow's carrier; kick_only must
// pick K. (The blue robot at the ball is blue's carrier, approaching; the tests follow yellow.)
constexpr auto kYellow = world::TeamColor::kYellow;

std::vector<world::WorldFrame> blocked_pass_frames(int n) {
  std::vector<world::WorldFrame> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(testing::FrameBuilder({0, 0}, static_cast<std::uint64_t>(i + 1))
                      .yellow(0, {-0.095, 0}, 0)
                      .yellow(1, {2.5, 0})
                      .blue(3, {0.25, 0.0})
                      .build());
  }
  return out;
}

TEST(CompareFrames, KickOnlyDivergesFromTheSdaOnABlockedPassUnderPressure) {
  const auto frames = blocked_pass_frames(12);
  skills::SkillsConfig k = skills::SkillsConfig::defaults();
  k.kick_only = true;
  const auto c = compare_frames(frames, skills::SkillsConfig::defaults(), k, 0.1, kYellow);
  EXPECT_EQ(c.carrier_frames, 12u);
  EXPECT_EQ(c.agree_frames, 0u);
  EXPECT_EQ(c.variant_restricted, 12u);
  ASSERT_EQ(c.spans.size(), 1u);
  EXPECT_EQ(c.spans[0].frames, 12u);
  EXPECT_EQ(c.spans[0].baseline->skill, Skill::kDribbleMove);
  EXPECT_EQ(c.spans[0].variant->skill, Skill::kKick);
}

TEST(CompareFrames, ALowerDeltaMovesTheBlockedPassOutOfTheFirstBranch) {
  const auto frames = blocked_pass_frames(6);
  skills::SkillsConfig low = skills::SkillsConfig::defaults();
  low.delta = 0;  // E > 0 on the blocked pass: Algorithm 1 goes on to A and P
  const auto c = compare_frames(frames, skills::SkillsConfig::defaults(), low, 0.1, kYellow);
  const auto from = static_cast<std::size_t>(skills::SdaBranch::kLowSuccess);
  std::uint64_t moved = 0;
  for (std::size_t to = 0; to < 4; ++to) moved += to == from ? 0 : c.branches[from][to];
  EXPECT_EQ(moved, 6u);
  EXPECT_EQ(c.variant_restricted, 0u);
}

TEST(CompareFrames, AVariantEqualToTheBaselineHasNoDivergentSpan) {
  const auto frames = blocked_pass_frames(12);
  const auto c = compare_frames(frames, skills::SkillsConfig::defaults(),
                                skills::SkillsConfig::defaults(), 0.1);
  EXPECT_DOUBLE_EQ(c.agreement(), 1.0);
  EXPECT_TRUE(c.spans.empty());
}

}  // namespace
}  // namespace skillscope::analyzers
