// Team-play rollouts (RolloutOpponent::kPlay, docs/compare.md): the team controller takes
// any logged frame (its sides, keepers, robot ids and counts), the referee resumes a logged
// set piece as the restart, the possession judge ends a rollout as the match's ground truth
// ends a possession, and both teams play from the logged frame.
#include <gtest/gtest.h>

#include <set>

#include "core/sim/match/match_referee.h"
#include "core/sim/match/team_controller.h"
#include "core/sim/rollout/possession_judge.h"
#include "core/sim/rollout/rollout.h"
#include "tests/support/frame_builder.h"

namespace skillscope::sim {
namespace {

using testing::FrameBuilder;
using world::TeamColor;

// A logged frame: yellow attacks +x (blue on the positive half), keepers 7 (yellow) and 12
// (blue), robots of odd ids, yellow 3 at the ball.
world::WorldFrame logged_frame() {
  auto f = FrameBuilder({1.0, 0.5})
               .yellow(7, {-4.2, 0.0})
               .yellow(3, {0.88, 0.5})
               .yellow(9, {2.0, -1.5})
               .yellow(21, {-1.0, 1.5})
               .blue(12, {4.2, 0.0})
               .blue(5, {1.6, 0.4})
               .blue(8, {2.5, -1.0})
               .build();
  f.referee.known = true;
  f.referee.blue_on_positive_half = true;
  f.referee.yellow.goalkeeper = 7;
  f.referee.blue.goalkeeper = 12;
  f.referee.command = world::Command::kForceStart;
  f.referee.running = true;
  return f;
}

TEST(TeamLayout, AMatchLayoutIsRobotsFromZeroWithBlueAttackingPlusX) {
  const TeamLayout blue = match_layout(TeamColor::kBlue, 3);
  EXPECT_EQ(blue.side, 1);
  EXPECT_EQ(blue.keeper, 0u);
  EXPECT_EQ(blue.robots, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(match_layout(TeamColor::kYellow, 6).side, -1);
}

TEST(TeamLayout, ALoggedFrameGivesItsSidesKeepersAndRobots) {
  const auto f = logged_frame();
  const TeamLayout y = frame_layout(f, TeamColor::kYellow), b = frame_layout(f, TeamColor::kBlue);
  EXPECT_EQ(y.side, 1);  // blue defends +x, so yellow attacks it
  EXPECT_EQ(b.side, -1);
  EXPECT_EQ(y.keeper, 7u);
  EXPECT_EQ(y.opponent_keeper, 12u);
  EXPECT_EQ(b.keeper, 12u);
  EXPECT_EQ(y.robots, (std::vector<std::uint32_t>{3, 7, 9, 21}));
  EXPECT_EQ(b.robots, (std::vector<std::uint32_t>{5, 8, 12}));
}

TEST(TeamLayout, WithoutTheRefereesFlagTheKeepersStandGivesTheSide) {
  auto f = logged_frame();
  f.referee.blue_on_positive_half.reset();
  EXPECT_EQ(frame_layout(f, TeamColor::kYellow).side, 1);  // yellow's keeper 7 at -4.2
  EXPECT_EQ(frame_layout(f, TeamColor::kBlue).side, -1);
}

TEST(TeamController, CommandsEveryRobotOfALoggedFrameWhateverItsIds) {
  const auto f = logged_frame();
  MatchReferee referee(f.field, MatchRules{});
  referee.resume(f.referee);
  TeamController yellow(TeamColor::kYellow, frame_layout(f, TeamColor::kYellow), SimParams{},
                        skills::SkillsConfig::defaults(), f.field, 1);
  const auto cmds = yellow.control(f, referee, 0.0);
  std::set<std::uint32_t> ids;
  std::string keeper_label;
  for (const auto& [ref, c] : cmds) {
    ids.insert(ref.id);
    if (ref.id == 7) keeper_label = c.label;
  }
  EXPECT_EQ(ids, (std::set<std::uint32_t>{3, 7, 9, 21}));
  EXPECT_EQ(keeper_label, "keeper");  // the referee's keeper, not robot 0
  // A robot that appears later gets actors too.
  auto g = f;
  g.robots.push_back(g.robots.front());
  g.robots.back().id = 40;
  EXPECT_EQ(yellow.control(g, referee, 0.1).size(), 5u);
}

TEST(MatchReferee, ResumesALoggedSetPieceAsTheRestartOfItsTeam) {
  MatchReferee r(world::FieldGeometry::division_b(), MatchRules{});
  world::RefereeState logged;
  logged.known = true;
  logged.command = world::Command::kStop;
  logged.next_command = world::Command::kDirectFreeYellow;
  logged.blue_on_positive_half = true;
  r.resume(logged);
  EXPECT_EQ(r.phase(), MatchPhase::kRunning);
  ASSERT_TRUE(r.restart_team());
  EXPECT_EQ(*r.restart_team(), TeamColor::kYellow);
  EXPECT_EQ(r.state().command, world::Command::kDirectFreeYellow);
  EXPECT_EQ(r.state().blue_on_positive_half, std::optional<bool>(true));
  logged.command = world::Command::kPrepareKickoffBlue;
  logged.next_command = world::Command::kNormalStart;
  r.resume(logged);
  EXPECT_EQ(*r.restart_team(), TeamColor::kBlue);  // the kick-off, taken at once
  logged.command = world::Command::kNormalStart;
  logged.running = true;
  r.resume(logged);
  EXPECT_FALSE(r.restart_team());
  EXPECT_EQ(r.state().command, world::Command::kNormalStart);
  logged.command = world::Command::kHalt;
  logged.running = false;
  logged.next_command.reset();
  r.resume(logged);
  EXPECT_EQ(r.state().command, world::Command::kForceStart);
}

// The judge on hand-made events: a world with the ball in the middle of the field.
struct JudgeCase {
  SimWorld world{SimParams{}, world::FieldGeometry::division_b()};
  PossessionJudge judge{PossessionJudgeParams{}, TeamColor::kYellow, 1};
  JudgeCase() { world.place_ball({0, 0}); }
  std::optional<world::RolloutEnd> at(double t, BallEventKind k, TeamColor team, std::uint32_t id) {
    return judge.update(world, {BallEvent{t, k, RobotId{team, id}, 1.0}});
  }
};

TEST(PossessionJudge, AKickEndsWhenATeammateTouchesItOrAnOpponent) {
  JudgeCase c;
  EXPECT_FALSE(c.at(0.0, BallEventKind::kKick, TeamColor::kYellow, 3));
  EXPECT_FALSE(c.at(0.1, BallEventKind::kTouch, TeamColor::kYellow, 3));  // kicker's grace
  EXPECT_EQ(c.at(0.8, BallEventKind::kTouch, TeamColor::kYellow, 9), world::RolloutEnd::kCompleted);
  JudgeCase d;
  d.at(0.0, BallEventKind::kKick, TeamColor::kYellow, 3);
  EXPECT_EQ(d.at(0.5, BallEventKind::kTouch, TeamColor::kBlue, 5), world::RolloutEnd::kLost);
  EXPECT_EQ(d.judge.kicks(), 1);
}

TEST(PossessionJudge, AStealIsLostALooseBallTakenCountsNoPossession) {
  JudgeCase c;
  c.at(0.0, BallEventKind::kDribbleStart, TeamColor::kYellow, 3);
  c.at(1.0, BallEventKind::kDribbleEnd, TeamColor::kYellow, 3);
  EXPECT_EQ(c.at(1.1, BallEventKind::kDribbleStart, TeamColor::kBlue, 5), world::RolloutEnd::kLost);
  JudgeCase d;
  d.at(0.0, BallEventKind::kDribbleStart, TeamColor::kYellow, 3);
  d.at(1.0, BallEventKind::kDribbleEnd, TeamColor::kYellow, 3);
  EXPECT_EQ(d.at(5.0, BallEventKind::kDribbleStart, TeamColor::kBlue, 5),
            world::RolloutEnd::kTimeout);  // long after: no steal, as the truth counts none
  JudgeCase e;
  EXPECT_EQ(e.at(0.5, BallEventKind::kKick, TeamColor::kBlue, 5), world::RolloutEnd::kTimeout);
}

TEST(PossessionJudge, AKickIntoTheOpponentsGoalIsKeptAndScoredOutOfTheFieldIsOut) {
  JudgeCase c;
  c.at(0.0, BallEventKind::kKick, TeamColor::kYellow, 3);
  c.world.place_ball({4.6, 0.1});  // over the +x goal line, in the goal: yellow attacks +x
  EXPECT_EQ(c.judge.update(c.world, {}), world::RolloutEnd::kKept);
  EXPECT_TRUE(c.judge.scored());
  JudgeCase d;
  d.at(0.0, BallEventKind::kKick, TeamColor::kYellow, 3);
  d.world.place_ball({1.0, 3.2});
  EXPECT_EQ(d.judge.update(d.world, {}), world::RolloutEnd::kOut);
  JudgeCase e;
  e.world.place_ball({1.0, 3.2});  // dribbled out: no kick, no possession counted
  EXPECT_EQ(e.judge.update(e.world, {}), world::RolloutEnd::kTimeout);
}

TEST(PlayRollout, BothTeamsPlayFromALoggedFrameUntilThePossessionEnds) {
  RolloutStart s;
  s.frame = logged_frame();
  s.carrier = {TeamColor::kYellow, 3};
  RolloutParams p;
  ASSERT_EQ(p.opponent, RolloutOpponent::kPlay);
  p.opponent_skills = skills::SkillsConfig::defaults();
  p.horizon = 8;
  std::set<int> ends;
  int stopped_early = 0;
  for (std::uint64_t k = 0; k < 4; ++k) {
    const RolloutResult a = run_rollout(s, skills::SkillsConfig::defaults(), p, 5, k);
    const RolloutResult b = run_rollout(s, skills::SkillsConfig::defaults(), p, 5, k);
    EXPECT_EQ(a.end, b.end);  // the same pair (seed, index): the same rollout
    EXPECT_EQ(a.physics_steps, b.physics_steps);
    EXPECT_LE(a.duration, p.horizon + 0.02);
    stopped_early += a.duration < p.horizon - 0.1;
    ends.insert(static_cast<int>(a.end));
  }
  EXPECT_GT(stopped_early, 0);  // possessions end before the horizon
}

TEST(PlayRollout, ALoggedFreeKickIsTakenByItsTeam) {
  RolloutStart s;
  s.frame = logged_frame();
  s.frame.referee.command = world::Command::kDirectFreeYellow;
  s.carrier = {TeamColor::kYellow, 3};
  RolloutParams p;
  p.opponent_skills = skills::SkillsConfig::defaults();
  p.horizon = 6;
  int kicked = 0;
  for (std::uint64_t k = 0; k < 3; ++k)
    kicked += run_rollout(s, skills::SkillsConfig::defaults(), p, 2, k).kicks > 0;
  EXPECT_GT(kicked, 0);
}

}  // namespace
}  // namespace skillscope::sim
