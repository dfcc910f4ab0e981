// The simulated referee through a whole game's stages: first half, half time with the
// teams switching sides, the second half and the end (issue 25, part 3).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/sim/match/match_referee.h"
#include "core/sim/match/match_runner.h"
#include "core/sim/match/team_controller.h"
#include "core/world/world_stream.h"
#include "tests/support/temp_dir.h"

namespace skillscope::sim {
namespace {

MatchRules short_halves() {
  MatchRules r;
  r.stage_duration = 20;
  r.half_time = 5;
  r.side_change_stop = 3;
  return r;
}

// Steps the referee every 0.1 s from `from` to `to` with a ball lying on the centre mark.
std::optional<Eigen::Vector2d> run(MatchReferee& ref, double from, double to) {
  std::optional<Eigen::Vector2d> placed;
  world::BallState ball;
  ball.vel = {0.5, 0};  // moving: no stall
  for (double t = from; t <= to + 1e-9; t += 0.1) {
    if (auto p = ref.update(t, ball, std::nullopt)) placed = p;
  }
  return placed;
}

TEST(GameStages, HalfTimeHaltsThenTheSidesSwitchAndTheOtherTeamKicksOffTheSecondHalf) {
  MatchReferee ref(world::FieldGeometry::division_b(), short_halves());
  run(ref, 0, 19.9);
  EXPECT_EQ(ref.state().stage, world::Stage::kNormalFirstHalf);
  EXPECT_EQ(ref.state().blue_on_positive_half, false);
  EXPECT_NEAR(ref.state().stage_time_left_us.value_or(-1) * 1e-6, 0.1, 1e-6);
  run(ref, 20.0, 20.0);
  EXPECT_EQ(ref.state().stage, world::Stage::kNormalHalfTime);
  EXPECT_EQ(ref.state().command, world::Command::kHalt);
  EXPECT_EQ(ref.phase(), MatchPhase::kHalt);
  EXPECT_FALSE(ref.state().running);
  EXPECT_NEAR(ref.state().stage_time_left_us.value_or(-1) * 1e-6, 5.0, 1e-6);
  run(ref, 20.1, 24.9);
  EXPECT_EQ(ref.state().stage, world::Stage::kNormalHalfTime);
  // The break ends: sides switched, the ball on the centre mark, STOP before the kick-off.
  const auto placed = run(ref, 25.0, 25.0);
  ASSERT_TRUE(placed);
  EXPECT_NEAR(placed->norm(), 0.0, 1e-12);
  EXPECT_EQ(ref.state().stage, world::Stage::kNormalSecondHalfPre);
  EXPECT_EQ(ref.state().blue_on_positive_half, true);
  EXPECT_EQ(ref.state().command, world::Command::kStop);
  EXPECT_EQ(ref.state().next_command, world::Command::kPrepareKickoffYellow);
  EXPECT_NEAR(ref.state().stage_time_left_us.value_or(-1) * 1e-6, 20.0, 1e-6);  // not yet running
  run(ref, 25.1, 28.0);
  EXPECT_EQ(ref.state().command, world::Command::kPrepareKickoffYellow);
  EXPECT_EQ(ref.restart_team(), world::TeamColor::kYellow);
  run(ref, 28.1, 30.5);
  EXPECT_EQ(ref.state().command, world::Command::kNormalStart);
  EXPECT_EQ(ref.state().stage, world::Stage::kNormalSecondHalf);
  const double left = ref.state().stage_time_left_us.value_or(-1) * 1e-6;
  EXPECT_GT(left, 19.0);
  EXPECT_LE(left, 20.0);
  // The second half runs out: the game is over.
  run(ref, 30.6, 52.0);
  EXPECT_EQ(ref.state().stage, world::Stage::kPostGame);
  EXPECT_EQ(ref.state().command, world::Command::kHalt);
  EXPECT_EQ(ref.state().stage_time_left_us.value_or(-1), 0);
  EXPECT_EQ(ref.state().blue_on_positive_half, true);
}

TEST(GameStages, InTheSecondHalfABallIntoThePositiveGoalIsYellowsGoal) {
  MatchReferee ref(world::FieldGeometry::division_b(), short_halves());
  run(ref, 0, 30.5);  // into the second half's running play
  ASSERT_EQ(ref.state().stage, world::Stage::kNormalSecondHalf);
  world::BallState ball;
  ball.pos = {4.6, 0.1};
  ball.vel = {2, 0};
  ref.update(31.0, ball, world::TeamColor::kYellow);
  ref.update(31.4, ball, world::TeamColor::kYellow);
  EXPECT_EQ(ref.state().yellow.score, 1u);
  EXPECT_EQ(ref.state().blue.score, 0u);
  const auto calls = ref.take_calls();
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back().kind, RefereeCall::Kind::kGoal);
  EXPECT_EQ(calls.back().team, world::TeamColor::kYellow);
}

TEST(GameStages, AfterTheSwitchTheTeamKeepsTheOtherGoalAndStandsStillDuringHalfTime) {
  const auto field = world::FieldGeometry::division_b();
  MatchReferee ref(field, short_halves());
  TeamController blue(world::TeamColor::kBlue, 3, SimParams{}, skills::SkillsConfig::defaults(),
                      field, 1);
  world::WorldFrame f;
  world::BallState ball;
  ball.pos = {1.0, 0.5};
  f.ball = ball;
  for (std::uint32_t id = 0; id < 3; ++id) {
    world::RobotState r;
    r.team = world::TeamColor::kBlue;
    r.id = id;
    r.pos = {-1.0 - id, 0.3 * id};
    f.robots.push_back(r);
  }
  auto keeper_x = [&](const std::vector<std::pair<RobotId, RobotCommand>>& cmds) {
    for (const auto& [ref_id, c] : cmds)
      if (ref_id.id == 0) return c.target_pos.x();
    return 0.0;
  };
  run(ref, 0, 5.0);
  EXPECT_LT(keeper_x(blue.control(f, ref, 5.0)), -4.0);  // blue keeps the -x goal
  run(ref, 5.1, 20.0);
  ASSERT_EQ(ref.phase(), MatchPhase::kHalt);
  for (const auto& [id, c] : blue.control(f, ref, 20.0)) {
    EXPECT_EQ(c.label, "halt");
    EXPECT_TRUE(c.target_pos.isApprox(f.robot(world::TeamColor::kBlue, id.id).value()->pos));
  }
  run(ref, 20.1, 26.0);
  ASSERT_EQ(ref.state().blue_on_positive_half, true);
  EXPECT_GT(keeper_x(blue.control(f, ref, 26.0)), 4.0);  // the +x goal now
}

TEST(GameStages, AMatchOverHalfTimeRecordsTheSwitchInTheLogAndTheTruth) {
  testing::TempDir dir;
  MatchParams p;
  p.duration = 30;
  p.robots_per_team = 3;
  p.rules.stage_duration = 10;
  p.rules.half_time = 2;
  p.rules.side_change_stop = 4;
  auto r = run_match(p, skills::SkillsConfig::defaults(), dir.file("m.log.gz"), dir.file("m.json"));
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  std::ifstream in(dir.file("m.json"));
  const auto truth = nlohmann::json::parse(in);
  ASSERT_EQ(truth["side_switches"].size(), 1u);
  EXPECT_EQ(truth["side_switches"][0]["blue_defends"], "positive_x");
  // 10 s, 2 s of half time, 4 s of STOP, 2 s to the kick-off, 10 s: over at 28 s.
  EXPECT_EQ(truth["final_stage"], "POST_GAME");
  // The log: the flag flips once, from false to true, and the second half's robots stand
  // on their new halves at its kick-off.
  auto stream = world::WorldStream::open(dir.file("m.log.gz"), {});
  ASSERT_TRUE(stream.ok());
  int flips = 0;
  std::optional<bool> last;
  std::optional<double> blue_keeper_x_at_kickoff;
  stream->for_each([&](const world::WorldFrame& f) {
    const auto now = f.referee.blue_on_positive_half;
    if (now && last && *now != *last) ++flips;
    if (now) last = now;
    if (!blue_keeper_x_at_kickoff && f.referee.stage == world::Stage::kNormalSecondHalf) {
      if (auto k = f.robot(world::TeamColor::kBlue, 0)) blue_keeper_x_at_kickoff = (*k)->pos.x();
    }
  });
  EXPECT_EQ(flips, 1);
  EXPECT_EQ(last, true);
  ASSERT_TRUE(blue_keeper_x_at_kickoff);
  EXPECT_GT(*blue_keeper_x_at_kickoff, 3.0);
}

}  // namespace
}  // namespace skillscope::sim
