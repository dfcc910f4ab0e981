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

TEST(MatchReferee, BallOverTheTouchLineStopsThenGivesTheOtherTeamAFreeKickInside) {
  const auto field = world::FieldGeometry::division_b();
  MatchReferee ref(field, MatchRules{});
  world::BallState ball;
  EXPECT_EQ(ref.phase(), MatchPhase::kStop);
  auto place = ref.update(1.0, ball, std::nullopt);  // first stop ends: kick-off
  ASSERT_TRUE(place);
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
  place = ref.update(6.9, ball, world::TeamColor::kBlue);
  ASSERT_TRUE(place);
  EXPECT_NEAR(place->y(), 3.0 - 0.2, 1e-9);
  EXPECT_EQ(ref.state().command, world::Command::kDirectFreeYellow);  // blue touched last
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
  ref.update(7.0, ball, world::TeamColor::kBlue);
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
