#include "analyzers/replay/variant_lanes.h"

#include <gtest/gtest.h>

namespace skillscope::replay {
namespace {

using analyzers::DivergentSpan;
using analyzers::VariantDecision;
using skills::Skill;

const Timestamp kOrigin = Timestamp::from_seconds(100);

VariantDecision row(std::uint64_t frame, Skill s, std::uint32_t robot = 1,
                    world::TeamColor team = world::TeamColor::kYellow) {
  VariantDecision d;
  d.frame_index = frame;
  d.t_rel = static_cast<double>(frame) * 0.1;
  d.time = kOrigin + Duration::seconds(d.t_rel);
  d.skill = s;
  d.robot = robot;
  d.team = team;
  return d;
}

DivergentSpan span(double t0, double t1) {
  DivergentSpan s;
  s.t_start = t0;
  s.t_end = t1;
  s.start = kOrigin + Duration::seconds(t0);
  s.end = kOrigin + Duration::seconds(t1);
  s.baseline = row(0, Skill::kDribbleMove);
  return s;
}

TEST(VariantLanes, ConsecutiveFramesOfOneCarrierAndSkillMakeOneSpan) {
  const auto lane =
      decision_lane({row(0, Skill::kKick), row(1, Skill::kKick), row(2, Skill::kDribbleRotate),
                     row(5, Skill::kDribbleRotate), row(6, Skill::kDribbleRotate, 2)},
                    LaneKind::kVariantB, kOrigin);
  EXPECT_EQ(lane.kind, LaneKind::kVariantB);
  ASSERT_EQ(lane.spans.size(), 4u);
  EXPECT_DOUBLE_EQ(lane.spans[0].t0, 0.0);
  EXPECT_DOUBLE_EQ(lane.spans[0].t1, 0.2);  // ends where the next skill starts
  EXPECT_EQ(lane.spans[0].category, Category::kSkillKick);
  EXPECT_DOUBLE_EQ(lane.spans[1].t1, 0.2);  // frame 3 missing: the span closed at frame 2
  EXPECT_DOUBLE_EQ(lane.spans[2].t0, 0.5);
  EXPECT_EQ(lane.spans[3].label, "DR y2");
}

TEST(VariantLanes, BothTeamsOnOneFrameKeepTheirOwnSpans) {
  const auto lane =
      decision_lane({row(0, Skill::kKick), row(0, Skill::kDribbleMove, 3, world::TeamColor::kBlue),
                     row(1, Skill::kKick), row(1, Skill::kDribbleMove, 3, world::TeamColor::kBlue)},
                    LaneKind::kVariantA, kOrigin);
  ASSERT_EQ(lane.spans.size(), 2u);
  EXPECT_DOUBLE_EQ(lane.spans[0].t1, 0.1);
  EXPECT_DOUBLE_EQ(lane.spans[1].t1, 0.1);
}

TEST(VariantLanes, DivergenceLaneLabelsBothSkillsAndANoDecisionSide) {
  auto s = span(1, 2);
  const auto lane = divergence_lane({s});
  ASSERT_EQ(lane.spans.size(), 1u);
  EXPECT_EQ(lane.spans[0].label, "DM>none");
  EXPECT_EQ(lane.spans[0].category, Category::kDivergence);
  EXPECT_NE(lane.spans[0].detail.find("B no decision"), std::string::npos);
}

TEST(VariantLanes, SpansSortByStartAndNextDivergenceStepsThroughThem) {
  auto late = span(5, 6);
  late.t_start = late.t_end = -1;  // set again from the times
  const auto spans = by_start({late, span(1, 2), span(3, 3.5)}, kOrigin);
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_DOUBLE_EQ(spans[0].t_start, 1);
  EXPECT_DOUBLE_EQ(spans[2].t_start, 5);
  EXPECT_EQ(next_divergence(spans, 0, true), 1.0);
  EXPECT_EQ(next_divergence(spans, 1, true), 3.0);  // strictly after: a press moves on
  EXPECT_EQ(next_divergence(spans, 5, true), std::nullopt);
  EXPECT_EQ(next_divergence(spans, 3, false), 1.0);
  EXPECT_EQ(next_divergence(spans, 3.2, false), 3.0);
  EXPECT_EQ(next_divergence(spans, 1, false), std::nullopt);
  EXPECT_EQ(next_divergence({}, 1, true), std::nullopt);
}

}  // namespace
}  // namespace skillscope::replay
