#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/log/log_summary.h"
#include "core/sim/match/match_referee.h"
#include "core/sim/match/match_runner.h"
#include "tests/support/log_builder.h"
#include "tests/support/temp_dir.h"

namespace skillscope::sim {
namespace {

skills::SkillsConfig skills_defaults() { return skills::SkillsConfig::defaults(); }

TEST(MatchReferee, BallOverTheTouchLineStopsThenTheOtherTeamPlacesItAndTakesTheFreeKick) {
  const auto field = world::FieldGeometry::division_b();
  MatchReferee ref(field, MatchRules{});
  world::BallState ball;
  EXPECT_EQ(ref.phase(), MatchPhase::kStop);
  // The first stop ends with the ball on the centre spot already: no placement.
  EXPECT_FALSE(ref.update(1.0, ball, std::nullopt));
  EXPECT_EQ(ref.state().command, world::Command::kPrepareKickoffBlue);
  ref.update(3.0, ball, std::nullopt);
  EXPECT_EQ(ref.state().command, world::Command::kNormalStart);
  EXPECT_TRUE(ref.state().running);
  ball.pos = {1.0, 3.1};
  ball.vel = {0, 1};
  ref.update(5.0, ball, world::TeamColor::kBlue);
  EXPECT_EQ(ref.state().command, world::Command::kNormalStart);  // the call is on its way
  ref.update(5.3, ball, world::TeamColor::kBlue);
  EXPECT_EQ(ref.state().command, world::Command::kStop);
  auto calls = ref.take_calls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].kind, RefereeCall::Kind::kOutTouchLine);
  ball.vel = {0, 0};
  // The STOP ends: yellow (blue touched last) places the ball 0.2 m inside the line.
  EXPECT_FALSE(ref.update(6.9, ball, world::TeamColor::kBlue));
  EXPECT_EQ(ref.phase(), MatchPhase::kPlacement);
  EXPECT_EQ(ref.state().command, world::Command::kBallPlacementYellow);
  EXPECT_FALSE(ref.state().running);
  ASSERT_TRUE(ref.designated_position());
  EXPECT_NEAR(ref.designated_position()->x(), 1.0, 1e-9);
  EXPECT_NEAR(ref.designated_position()->y(), 3.0 - 0.2, 1e-9);
  EXPECT_EQ(ref.state().next_command, world::Command::kDirectFreeYellow);
  // Near the spot but the placer still touches it: not placed yet.
  ball.pos = {1.05, 2.75};
  ref.update(9.0, ball, world::TeamColor::kYellow, 0.01);
  EXPECT_EQ(ref.phase(), MatchPhase::kPlacement);
  // Let go and cleared: PLACEMENT_SUCCEEDED, a short STOP, then the free kick.
  ref.update(9.5, ball, world::TeamColor::kYellow, 0.2);
  EXPECT_EQ(ref.state().command, world::Command::kStop);
  ASSERT_EQ(ref.state().new_events.size(), 1u);
  const auto& ev = ref.state().new_events[0];
  EXPECT_EQ(ev.type, world::game_event::kPlacementSucceeded);
  EXPECT_EQ(ev.by_team, 1);
  ASSERT_TRUE(ev.time_taken);
  EXPECT_NEAR(*ev.time_taken, 2.6, 1e-9);
  EXPECT_FALSE(ref.designated_position());
  EXPECT_FALSE(ref.update(11.0, ball, world::TeamColor::kYellow, 0.2));  // no hand placement
  EXPECT_EQ(ref.state().command, world::Command::kDirectFreeYellow);
  EXPECT_TRUE(ref.state().running);
}

TEST(MatchReferee, APlacementThatTimesOutFailsAndTheRefereePlacesTheBall) {
  MatchRules rules;
  rules.placement_timeout = 5;
  MatchReferee ref(world::FieldGeometry::division_b(), rules);
  world::BallState ball;
  ref.update(1.0, ball, std::nullopt);
  ref.update(3.0, ball, std::nullopt);
  ball.pos = {1.0, 3.1};
  ref.update(5.0, ball, world::TeamColor::kBlue);
  ref.update(5.3, ball, world::TeamColor::kBlue);
  ref.update(6.9, ball, world::TeamColor::kBlue);
  ASSERT_EQ(ref.phase(), MatchPhase::kPlacement);
  ref.update(11.8, ball, world::TeamColor::kBlue);
  EXPECT_EQ(ref.phase(), MatchPhase::kPlacement);
  ref.update(11.9, ball, world::TeamColor::kBlue);  // 5 s: the placement failed
  EXPECT_EQ(ref.state().command, world::Command::kStop);
  ASSERT_EQ(ref.state().new_events.size(), 1u);
  EXPECT_EQ(ref.state().new_events[0].type, world::game_event::kPlacementFailed);
  EXPECT_EQ(ref.state().yellow.placement_failures, 1u);
  const auto place = ref.update(13.4, ball, world::TeamColor::kBlue);
  ASSERT_TRUE(place);  // the referee puts the ball on the spot by hand
  EXPECT_NEAR(place->y(), 2.8, 1e-9);
  EXPECT_EQ(ref.state().command, world::Command::kDirectFreeYellow);
}

TEST(MatchReferee, ACrashIsAFoulOfTheFasterTeamAndPlayGoesOn) {
  MatchReferee ref(world::FieldGeometry::division_b(), MatchRules{});
  world::BallState ball;
  ref.update(1.0, ball, std::nullopt);
  ref.update(3.0, ball, std::nullopt);
  ref.update(4.0, ball, std::nullopt);
  ref.crash(4.0, RobotId{world::TeamColor::kBlue, 3}, RobotId{world::TeamColor::kYellow, 2},
            {1.0, 0.5}, 2.1);
  EXPECT_EQ(ref.state().command, world::Command::kNormalStart);
  EXPECT_EQ(ref.state().blue.fouls, 1u);
  EXPECT_EQ(ref.state().yellow.fouls, 0u);
  ASSERT_EQ(ref.state().new_events.size(), 1u);
  const auto& e = ref.state().new_events[0];
  EXPECT_EQ(e.type, world::game_event::kBotCrashUnique);
  EXPECT_EQ(e.by_team, 2);
  EXPECT_EQ(e.by_bot, 3u);
  EXPECT_EQ(e.victim_bot, 2u);
}

TEST(MatchReferee, GoalScoresAndTheConcedingTeamKicksOff) {
  MatchReferee ref(world::FieldGeometry::division_b(), MatchRules{});
  world::BallState ball;
  ref.update(1.0, ball, std::nullopt);
  ref.update(3.0, ball, std::nullopt);
  ball.pos = {4.6, 0.1};  // into the +x goal: blue attacks +x
  ball.vel = {2, 0};
  ref.update(4.0, ball, world::TeamColor::kBlue);
  EXPECT_EQ(ref.state().blue.score, 0u);
  ref.update(4.3, ball, world::TeamColor::kBlue);
  EXPECT_EQ(ref.state().blue.score, 1u);
  ASSERT_EQ(ref.state().new_events.size(), 1u);
  EXPECT_EQ(ref.state().new_events[0].type, 8);
  // Yellow carries the ball back to the centre spot, then kicks off.
  ref.update(7.0, ball, world::TeamColor::kBlue);
  EXPECT_EQ(ref.state().command, world::Command::kBallPlacementYellow);
  ASSERT_TRUE(ref.designated_position());
  EXPECT_NEAR(ref.designated_position()->norm(), 0, 1e-9);
  EXPECT_EQ(ref.state().next_command, world::Command::kPrepareKickoffYellow);
  ball.pos = {0.05, 0};
  ball.vel = {0, 0};
  ref.update(10.0, ball, world::TeamColor::kYellow, 0.3);
  ref.update(11.5, ball, world::TeamColor::kYellow, 0.3);
  EXPECT_EQ(ref.state().command, world::Command::kPrepareKickoffYellow);
}

TEST(MatchRunner, SameSeedGivesTheSameLogAndTruthOtherSeedsDiffer) {
  testing::TempDir dir;
  MatchParams p;
  p.duration = 12;
  for (const char* name : {"a", "b"}) {
    ASSERT_TRUE(run_match(p, skills_defaults(), dir.file(std::string(name) + ".log"),
                          dir.file(std::string(name) + ".json"))
                    .ok());
  }
  p.seed = 2;
  ASSERT_TRUE(run_match(p, skills_defaults(), dir.file("c.log"), dir.file("c.json")).ok());
  EXPECT_TRUE(testing::read_file(dir.file("a.log")) == testing::read_file(dir.file("b.log")));
  auto ja = nlohmann::json::parse(testing::read_file(dir.file("a.json")));
  auto jb = nlohmann::json::parse(testing::read_file(dir.file("b.json")));
  ja.erase("log");  // the only field that names the file
  jb.erase("log");
  EXPECT_TRUE(ja == jb);
  EXPECT_FALSE(testing::read_file(dir.file("a.log")) == testing::read_file(dir.file("c.log")));
}

TEST(MatchRunner, RecordsAValidLogWithTeamsScoreAndExecutedSkills) {
  testing::TempDir dir;
  MatchParams p;
  p.duration = 30;
  auto r = run_match(p, skills_defaults(), dir.file("m.log.gz"), dir.file("m.json"));
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  auto s = log::summarize_log(dir.file("m.log.gz"));
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->clean());
  EXPECT_EQ(s->compression, log::Compression::kGzip);
  EXPECT_EQ(s->cameras.size(), 4u);
  EXPECT_EQ(*s->blue_name, "Sim Blue");
  EXPECT_NEAR(s->duration().to_seconds(), 30, 0.5);
  std::ifstream in(dir.file("m.json"));
  const auto truth = nlohmann::json::parse(in);
  EXPECT_EQ(truth["format"], "skillscope-sim-match-truth/1");
  EXPECT_EQ(truth["kicks"].size(), static_cast<std::size_t>(r->kicks));
  bool saw_skill = false;
  for (const auto& seg : truth["executed"])
    saw_skill =
        saw_skill || seg["label"] == "DR" || seg["label"] == "AnotD" || seg["label"] == "DM";
  EXPECT_TRUE(saw_skill);
  EXPECT_EQ(*s->yellow_score, truth["score"]["yellow"].get<std::uint32_t>());
}

TEST(MatchRunner, RefusesImpossibleTeams) {
  testing::TempDir dir;
  MatchParams p;
  p.robots_per_team = 7;
  EXPECT_FALSE(run_match(p, skills_defaults(), dir.file("m.log"), dir.file("m.json")).ok());
}

}  // namespace
}  // namespace skillscope::sim
