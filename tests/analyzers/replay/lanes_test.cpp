#include "analyzers/replay/lanes.h"

#include <gtest/gtest.h>

#include "analyzers/replay/event_rows.h"
#include "analyzers/replay/range_stats.h"

namespace skillscope::replay {
namespace {

constexpr std::int64_t kT0 = 1'000'000'000'000;

Timestamp at(double s) { return Timestamp::from_ns(kT0) + Duration::seconds(s); }

skills::DecisionRow row(std::uint64_t frame, double t, skills::Skill skill, std::uint32_t robot = 3,
                        world::TeamColor team = world::TeamColor::kBlue) {
  skills::DecisionRow r;
  r.frame_index = frame;
  r.time = at(t);
  r.team = team;
  r.robot = robot;
  r.decision.skill = skill;
  return r;
}

TEST(LaneBuilder, ConsecutiveFramesWithOneSkillMakeOneSpan) {
  LaneBuilder b(at(0), analyzers::default_analyzer_config());
  for (std::uint64_t i = 0; i < 10; ++i)
    b.add_decision(row(i, 0.1 * static_cast<double>(i), skills::Skill::kDribbleRotate));
  const auto lanes = b.snapshot();
  const auto& spans = lanes.lane(LaneKind::kSdaBlue).spans;
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].category, Category::kSkillRotate);
  EXPECT_DOUBLE_EQ(spans[0].t0, 0.0);
  EXPECT_NEAR(spans[0].t1, 0.9, 1e-9);
  EXPECT_TRUE(lanes.lane(LaneKind::kSdaYellow).spans.empty());
}

TEST(LaneBuilder, ASkillChangeOrAFrameGapStartsANewSpan) {
  LaneBuilder b(at(0), analyzers::default_analyzer_config());
  b.add_decision(row(0, 0.0, skills::Skill::kAlignNonDribbling));
  b.add_decision(row(1, 0.1, skills::Skill::kAlignNonDribbling));
  b.add_decision(row(2, 0.2, skills::Skill::kKick));
  b.add_decision(row(7, 0.7, skills::Skill::kKick));  // frames 3-6 had no carrier of blue
  const auto spans = b.snapshot().lane(LaneKind::kSdaBlue).spans;
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_EQ(spans[0].category, Category::kSkillAlign);
  EXPECT_EQ(spans[1].category, Category::kSkillKick);
  EXPECT_NEAR(spans[1].t1, 0.2, 1e-9);
  EXPECT_NEAR(spans[2].t0, 0.7, 1e-9);
}

TEST(LaneBuilder, RefereeCommandsAreMarkedWhenTheCounterMoves) {
  LaneBuilder b(at(0), analyzers::default_analyzer_config());
  world::WorldFrame f;
  f.referee.known = true;
  f.referee.stage = world::Stage::kNormalFirstHalf;
  for (int i = 0; i < 30; ++i) {
    f.index = static_cast<std::uint64_t>(i);
    f.time = at(0.1 * i);
    f.referee.command = i < 10 ? world::Command::kStop : world::Command::kForceStart;
    f.referee.command_counter = i < 10 ? 1 : (i < 20 ? 2 : 3);
    b.add_frame(f);
  }
  const auto lanes = b.snapshot();
  const auto& marks = lanes.lane(LaneKind::kReferee).marks;
  ASSERT_EQ(marks.size(), 3u);
  EXPECT_EQ(marks[0].label, "STOP");
  EXPECT_EQ(marks[1].label, "FORCE_START");
  EXPECT_NEAR(marks[2].t, 2.0, 1e-9);
}

// Ten seconds at 10 Hz: play runs for 0-4 s, stops for 4-7 s, runs again.
void add_stop_in_the_middle(LaneBuilder& b) {
  world::WorldFrame f;
  f.referee.known = true;
  f.referee.stage = world::Stage::kNormalFirstHalf;
  for (int i = 0; i <= 100; ++i) {
    f.index = static_cast<std::uint64_t>(i);
    f.time = at(0.1 * i);
    f.referee.running = i < 40 || i >= 70;
    f.referee.command = f.referee.running ? world::Command::kForceStart : world::Command::kStop;
    b.add_frame(f);
  }
}

TEST(LaneBuilder, RunningPlayLeavesOutStoppedFramesWithOnlyRunningPlayOn) {
  LaneBuilder b(at(0), analyzers::default_analyzer_config());
  add_stop_in_the_middle(b);
  const auto lanes = b.snapshot();
  ASSERT_EQ(lanes.running.size(), 2u);
  EXPECT_NEAR(lanes.running[0].second, 4.0, 1e-9);
  EXPECT_NEAR(lanes.running[1].first, 7.0, 1e-9);
}

TEST(LaneBuilder, RunningPlayHonoursOnlyRunningPlayOffAStoppedFrameCounts) {
  auto cfg = analyzers::default_analyzer_config();
  cfg.only_running_play = false;
  LaneBuilder b(at(0), cfg);
  add_stop_in_the_middle(b);
  const auto lanes = b.snapshot();
  ASSERT_EQ(lanes.running.size(), 1u);  // as analyzers::counts_as_play takes every frame
  EXPECT_NEAR(lanes.running[0].first, 0.0, 1e-9);
  EXPECT_NEAR(lanes.running[0].second, 10.0, 1e-9);
  // A range's Table 1 takes its running seconds from these stretches.
  analyzers::AnalysisResult r;
  const auto stats = range_stats(RangeStatsInput{&r, &lanes, at(0), "", ""}, between(3, 8));
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_NEAR(stats[0].figures.running_s, 5.0, 1e-9);
}

TEST(LaneBuilder, RefereeSpansKeepTheirStageAndTheHalvesAreFoundByItNotByTheLabel) {
  LaneBuilder b(at(0), analyzers::default_analyzer_config());
  world::WorldFrame f;
  f.referee.known = true;
  const world::Stage stages[] = {world::Stage::kNormalFirstHalf, world::Stage::kNormalHalfTime,
                                 world::Stage::kNormalSecondHalf};
  for (int i = 0; i < 30; ++i) {
    f.index = static_cast<std::uint64_t>(i);
    f.time = at(0.1 * i);
    f.referee.stage = stages[i / 10];
    b.add_frame(f);
  }
  auto lanes = b.snapshot();
  auto& spans = lanes.lane(LaneKind::kReferee).spans;
  ASSERT_EQ(spans.size(), 3u);
  for (std::size_t i = 0; i < spans.size(); ++i) {
    EXPECT_EQ(spans[i].stage, stages[i]);
    spans[i].label = "relabelled";  // what is drawn does not decide the half
  }
  const auto halves = half_spans(lanes);
  ASSERT_EQ(halves.size(), 2u);
  EXPECT_EQ(halves[0].name, "first");
  EXPECT_EQ(halves[1].name, "second");
  EXPECT_NEAR(halves[1].t0, 2.0, 1e-9);
  const auto second = half_range(lanes, world::Stage::kNormalSecondHalf);
  ASSERT_EQ(second.spans.size(), 1u);
  EXPECT_NEAR(second.spans[0].first, 2.0, 1e-9);
}

TEST(Lanes, EachLaneIsFoundByItsKindEvenWhenEmpty) {
  const Lanes lanes;
  for (LaneKind k : kLanes) {
    EXPECT_EQ(lanes.lane(k).kind, k);
    EXPECT_TRUE(lanes.lane(k).spans.empty());
  }
}

TEST(LaneBuilder, VisionGapsAndABallLostForMoreThanAFewFramesShowInTheDataQualityLane) {
  LaneBuilder b(at(0), analyzers::default_analyzer_config());
  world::WorldFrame f;
  f.ball = world::BallState{};
  double t = 0;
  for (int i = 0; i < 20; ++i) {
    t += i == 10 ? 0.5 : 0.016;
    f.time = at(t);
    f.ball->seen = (i < 5 || i > 8) && i != 14;  // 4 frames unseen, then a single miss
    b.add_frame(f);
  }
  const auto lanes = b.snapshot();
  const auto& spans = lanes.lane(LaneKind::kDataQuality).spans;
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].category, Category::kBallUnseen);
  EXPECT_EQ(spans[1].category, Category::kCameraGap);
  EXPECT_NEAR(spans[1].t1 - spans[1].t0, 0.5, 1e-9);
}

TEST(NextEvent, FindsTheNearestEventOfTheKindEachWay) {
  LaneBuilder b(at(0), analyzers::default_analyzer_config());
  analyzers::AnalysisResult r;
  auto pass = [&](double t, analyzers::PassOutcome o) {
    analyzers::PassEvent p;
    p.kick.time = at(t);
    p.outcome = o;
    r.passes.push_back(p);
    r.kicks.push_back(p.kick);
  };
  pass(1.0, analyzers::PassOutcome::kCompleted);
  pass(2.0, analyzers::PassOutcome::kIntercepted);
  pass(3.0, analyzers::PassOutcome::kCompleted);
  b.set_events(r, {});
  const auto lanes = b.snapshot();
  EXPECT_EQ(lanes.lane(LaneKind::kKicks).marks.size(), 3u);  // a kick that is a pass is marked once
  EXPECT_DOUBLE_EQ(*next_event(lanes, EventKind::kPassCompleted, 1.0, true), 3.0);
  EXPECT_DOUBLE_EQ(*next_event(lanes, EventKind::kPassCompleted, 3.0, false), 1.0);
  EXPECT_DOUBLE_EQ(*next_event(lanes, EventKind::kKick, 1.5, true), 2.0);
  EXPECT_DOUBLE_EQ(*next_event(lanes, EventKind::kPassFailed, 0.0, true), 2.0);
  EXPECT_FALSE(next_event(lanes, EventKind::kGoal, 0.0, true));
  EXPECT_FALSE(next_event(lanes, EventKind::kPassCompleted, 3.0, true));
}

TEST(NextEvent, SkillChangesAreWhereTheSdaPicksAnotherSkill) {
  LaneBuilder b(at(0), analyzers::default_analyzer_config());
  b.add_decision(row(0, 0.0, skills::Skill::kAlignNonDribbling));
  b.add_decision(row(1, 0.1, skills::Skill::kAlignNonDribbling));
  b.add_decision(row(2, 0.2, skills::Skill::kKick));
  const auto lanes = b.snapshot();
  EXPECT_NEAR(*next_event(lanes, EventKind::kSkillChange, 0.0, true), 0.2, 1e-9);
}

}  // namespace
}  // namespace skillscope::replay
