// The analyzers through a whole game's stages: the teams switch sides at half time
// (blue_team_on_positive_half flips), and shots and goals follow the goal each team
// attacks now.
#include <gtest/gtest.h>

#include "analyzers/match_analyzer.h"
#include "analyzers/table1.h"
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

}  // namespace
}  // namespace skillscope::analyzers
