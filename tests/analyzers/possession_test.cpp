#include "analyzers/possession.h"

#include <gtest/gtest.h>

#include "tests/support/scripted_scene.h"

namespace skillscope::analyzers {
namespace {

using testing::ScriptedScene;
using world::TeamColor;

TEST(Possession, RobotNearTheBallForAMomentGivesItsTeamTheBall) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kYellow, 2, {2, 0}, 3.14);
  s.ball().pos = {0.12, 0};
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  PossessionTracker p{default_analyzer_config().possession};
  std::optional<Timestamp> granted;
  for (const auto& f : frames) {
    p.update(f, false);
    if (!granted && p.team()) granted = f.time;
  }
  ASSERT_TRUE(p.team());
  EXPECT_EQ(*p.team(), TeamColor::kBlue);
  EXPECT_EQ(p.holder()->id, 1u);
  EXPECT_NEAR((*granted - frames.front().time).to_seconds(), 0.1, 0.02);
  auto changes = p.take_changes();
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].from);
  EXPECT_EQ(*changes[0].to, TeamColor::kBlue);
}

TEST(Possession, BothNearIsContestedAndKeepsTheHolder) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kYellow, 2, {0.5, 0}, 3.14);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.3, frames);
  s.robot(TeamColor::kYellow, 2).pos = {0.2, 0};  // now pressing on the ball
  s.run(0.3, frames);
  PossessionTracker p{default_analyzer_config().possession};
  for (const auto& f : frames) p.update(f, false);
  EXPECT_TRUE(p.contested());
  EXPECT_EQ(*p.team(), TeamColor::kBlue);
}

TEST(Possession, NobodyHoldsAfterBothTeamsAreFarForTheReleaseTime) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kYellow, 2, {3, 0}, 0);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.3, frames);
  s.kick(0.6);  // a slow roll away from everyone
  s.run(1.2, frames);
  PossessionTracker p{default_analyzer_config().possession};
  for (const auto& f : frames) p.update(f, false);
  EXPECT_TRUE(p.team());  // not yet: 1.2 s < 1.5 s
  s.run(0.6, frames);
  for (std::size_t i = frames.size() - 36; i < frames.size(); ++i) p.update(frames[i], false);
  EXPECT_FALSE(p.team());
}

TEST(Possession, PassInFlightKeepsPossession) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.3, frames);
  s.kick(1.0);
  s.run(2.5, frames);
  PossessionTracker p{default_analyzer_config().possession};
  for (const auto& f : frames) p.update(f, true);
  EXPECT_EQ(*p.team(), TeamColor::kBlue);
}

TEST(Possession, OpponentKeepingTheBallCloseForOneSecondIsASteal) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kYellow, 2, {0.4, 0}, 3.14159);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  // Yellow 2 drives onto the ball and holds it; blue 1 backs off.
  s.robot(TeamColor::kYellow, 2).pos = {0.19, 0};
  s.attach(TeamColor::kYellow, 2);
  s.robot(TeamColor::kBlue, 1).vel = {-0.5, 0};
  s.run(1.5, frames);
  PossessionTracker p{default_analyzer_config().possession};
  for (const auto& f : frames) p.update(f, false);
  auto steals = p.take_steals();
  ASSERT_EQ(steals.size(), 1u);
  EXPECT_EQ(steals[0].by.team, TeamColor::kYellow);
  EXPECT_EQ(steals[0].from, TeamColor::kBlue);
  EXPECT_EQ(*p.team(), TeamColor::kYellow);
}

TEST(Possession, BriefOpponentContactIsNoSteal) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kYellow, 2, {0.19, 0}, 3.14159);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);  // contested, shorter than 1 s in total
  PossessionTracker p{default_analyzer_config().possession};
  for (const auto& f : frames) p.update(f, false);
  EXPECT_TRUE(p.take_steals().empty());
}

}  // namespace
}  // namespace skillscope::analyzers
