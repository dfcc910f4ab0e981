// The analyzers through a whole game's stages: the teams switch sides at half time
// (blue_team_on_positive_half flips), and shots and goals follow the goal each team
// attacks now.
#include <gtest/gtest.h>

#include "analyzers/field_sides.h"
#include "analyzers/match_analyzer.h"
#include "analyzers/table1.h"
#include "core/world/referee_tracker.h"
#include "tests/support/frame_builder.h"
#include "tests/support/scripted_scene.h"

namespace skillscope::analyzers {
namespace {

using testing::ScriptedScene;
using world::TeamColor;

AnalysisResult analyze(const std::vector<world::WorldFrame>& frames) {
  MatchAnalyzer m{default_analyzer_config(), {}};
  for (const auto& f : frames) m.on_frame(f);
  m.finish();
  return m.result();
}

TEST(GameStages, AfterTheSideSwitchAShotAtTheOtherGoalIsAShotAndAGoal) {
  ScriptedScene s;
  // The first half: blue defends negative x and attacks +x.
  s.frame().referee.blue_on_positive_half = false;
  s.add(TeamColor::kBlue, 3, {-3.5, 0.1}, kPi);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  // Half time: blue now defends +x and attacks -x.
  s.frame().referee.stage = world::Stage::kNormalSecondHalf;
  s.frame().referee.blue_on_positive_half = true;
  s.attach(TeamColor::kBlue, 3);
  s.run(0.5, frames);
  s.kick(4.0);
  s.run(0.6, frames, [](ScriptedScene&, double) {});
  s.frame().referee.blue.score = 1;
  s.run(1.0, frames);
  const auto r = analyze(frames);
  ASSERT_EQ(r.passes.size(), 1u);
  EXPECT_TRUE(r.passes[0].shot);
  EXPECT_EQ(r.passes[0].outcome, PassOutcome::kGoal);
  EXPECT_TRUE(r.passes[0].goal_confirmed);
  // Table 1's figures: blue's shot and goal.
  const MatchFigures f = team_stats(r, TeamColor::kBlue).figures;
  EXPECT_EQ(f.shots, 1);
  EXPECT_EQ(f.goals, 1);
}

TEST(GameStages, AfterTheSideSwitchAKickTowardTheFirstHalfsGoalIsNoShot) {
  ScriptedScene s;
  s.frame().referee.blue_on_positive_half = false;
  s.add(TeamColor::kBlue, 3, {3.5, 0.1}, 0);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.frame().referee.blue_on_positive_half = true;  // +x is blue's own goal now
  s.attach(TeamColor::kBlue, 3);
  s.run(0.5, frames);
  s.kick(2.0);
  s.run(2.5, frames);
  const auto r = analyze(frames);
  ASSERT_FALSE(r.passes.empty());
  EXPECT_FALSE(r.passes[0].shot);
}

TEST(GameStages, WithoutTheRefereeFlagTheKeeperOfTheSecondHalfTellsTheNewSides) {
  FieldSides sides;
  // The first half: blue's keeper (robot 0) guards -x; no blue_on_positive_half.
  auto first = testing::FrameBuilder().blue(0, {-4.2, 0.0}).yellow(0, {4.2, 0.0}).build();
  first.referee.blue_on_positive_half.reset();
  first.referee.stage = world::Stage::kNormalFirstHalf;
  for (int i = 0; i < 100; ++i) sides.update(first);
  EXPECT_EQ(sides.defended_side(TeamColor::kBlue), -1);
  // The second half, a new keeper id for blue (3) on the other goal: a few frames are
  // enough, the first half's hundred no longer count.
  auto second = testing::FrameBuilder().blue(3, {4.2, 0.0}).yellow(0, {-4.2, 0.0}).build();
  second.referee.blue_on_positive_half.reset();
  second.referee.stage = world::Stage::kNormalSecondHalf;
  second.referee.blue.goalkeeper = 3;
  for (int i = 0; i < 5; ++i) sides.update(second);
  EXPECT_EQ(sides.defended_side(TeamColor::kBlue), 1);
  EXPECT_EQ(sides.defended_side(TeamColor::kYellow), -1);
  EXPECT_EQ(sides.attacked_side(TeamColor::kBlue), -1);
}

TEST(GameStages, DuringATimeoutAndAtHalfTimeNobodyHasTheBall) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 3, {1.0, 0.0}, 0);
  s.attach(TeamColor::kBlue, 3);
  std::vector<world::WorldFrame> frames;
  s.run(1.0, frames);  // running play: blue holds the ball
  const auto before = analyze(frames);
  EXPECT_GT(before.blue_possession_s, 0.5);
  // A timeout for yellow, then half time: no running play, so no possession, however long
  // the robot keeps the ball (as the referee tracker judges the command and stage).
  auto& ref = s.frame().referee;
  ref.command = world::Command::kTimeoutYellow;
  ref.running = world::is_running(ref.command, ref.stage);
  s.run(2.0, frames);
  ref.command = world::Command::kHalt;
  ref.stage = world::Stage::kNormalHalfTime;
  ref.running = world::is_running(ref.command, ref.stage);
  s.run(2.0, frames);
  const auto after = analyze(frames);
  EXPECT_FALSE(ref.running);
  EXPECT_NEAR(after.blue_possession_s, before.blue_possession_s, 0.05);
  EXPECT_NEAR(after.running_s, before.running_s, 0.05);
  EXPECT_EQ(after.yellow_possession_s, 0.0);
}

}  // namespace
}  // namespace skillscope::analyzers
