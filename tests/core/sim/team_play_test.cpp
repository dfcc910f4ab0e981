// Team play in simulated matches: who holds the ball for the defenders, where the robot
// that does not press blocks, whom the supporters mark, and that the per-team settings
// change what a team does.
#include "core/sim/match/team_play.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/sim/match/match_runner.h"
#include "tests/support/frame_builder.h"
#include "tests/support/temp_dir.h"

namespace skillscope::sim {
namespace {

using testing::FrameBuilder;
using world::TeamColor;

TEST(TeamPlay, AnOpponentNearerTheBallThanTheTeamHoldsIt) {
  const TeamPlay play;
  const auto f = FrameBuilder({0, 0}).blue(2, {0.1, 0}).yellow(3, {-0.5, 0}).build();
  const auto h = opponent_holder(f, TeamColor::kYellow, play);
  ASSERT_TRUE(h);
  EXPECT_EQ((*h)->id, 2u);
  EXPECT_FALSE(opponent_holder(f, TeamColor::kBlue, play));  // blue's own robot
}

TEST(TeamPlay, NobodyHoldsABallTheTeamIsAsNearOrThatIsFree) {
  const TeamPlay play;
  const auto tie = FrameBuilder({0, 0}).blue(2, {0.1, 0}).yellow(3, {-0.09, 0}).build();
  EXPECT_FALSE(opponent_holder(tie, TeamColor::kYellow, play));
  const auto free_ball = FrameBuilder({0, 0}).blue(2, {0.5, 0}).yellow(3, {-1, 0}).build();
  EXPECT_FALSE(opponent_holder(free_ball, TeamColor::kYellow, play));
  const auto no_ball = FrameBuilder({0, 0}).blue(2, {0.1, 0}).no_ball().build();
  EXPECT_FALSE(opponent_holder(no_ball, TeamColor::kYellow, play));
}

TEST(TeamPlay, TheBlockSpotLiesOnTheWayToTheOwnGoal) {
  TeamPlay play;
  play.block_distance = 0.8;
  const Eigen::Vector2d spot = block_spot({1, 0}, {-4.5, 0}, play);
  EXPECT_NEAR((spot - Eigen::Vector2d(0.2, 0)).norm(), 0, 1e-12);
  // Nearer the goal than block_distance: halfway.
  EXPECT_NEAR((block_spot({-4.0, 0}, {-4.5, 0}, play) - Eigen::Vector2d(-4.25, 0)).norm(), 0,
              1e-12);
}

TEST(TeamPlay, ThePressSpotLiesBeyondTheBallOnTheHoldersLine) {
  TeamPlay play;
  play.press_distance = 0.4;
  const Eigen::Vector2d spot = press_spot({1, 1}, {0.9, 1}, play);
  EXPECT_NEAR((spot - Eigen::Vector2d(1.4, 1)).norm(), 0, 1e-12);
  // A holder on the ball (no line through it): still press_distance away.
  EXPECT_NEAR((press_spot({1, 1}, {1, 1}, play) - Eigen::Vector2d(1, 1)).norm(), 0.4, 1e-12);
}

TEST(TeamPlay, EachMarkerTakesTheNearestFreeOpponentButNotTheHolderOrKeeper) {
  TeamPlay play;
  play.mark_distance = 0.4;
  const auto f = FrameBuilder({0, 0})
                     .blue(0, {4.2, 0})  // keeper
                     .blue(1, {0.1, 0})  // holder
                     .blue(2, {2.0, 1.0})
                     .blue(3, {2.0, -1.0})
                     .yellow(4, {1.5, 1.2})
                     .yellow(5, {1.6, 0.9})
                     .build();
  const auto marks = marking_spots(f, TeamColor::kYellow, {4, 5}, 1u, play);
  ASSERT_EQ(marks.size(), 2u);
  EXPECT_EQ(marks[0].first, 4u);
  const Eigen::Vector2d toward = Eigen::Vector2d(-2.0, -1.0).normalized() * 0.4;
  EXPECT_NEAR((marks[0].second - (Eigen::Vector2d(2.0, 1.0) + toward)).norm(), 0, 1e-12);
  // Blue 2 is taken: yellow 5 marks blue 3.
  EXPECT_EQ(marks[1].first, 5u);
  EXPECT_GT(marks[1].second.y(), -1.0);
  EXPECT_LT(marks[1].second.y(), 0.0);
}

std::set<std::string> labels_of(const std::string& truth_path, TeamColor team) {
  std::ifstream in(truth_path);
  const auto truth = nlohmann::json::parse(in);
  std::set<std::string> out;
  for (const auto& seg : truth["executed"]) {
    if (seg["robot"]["team"] == (team == TeamColor::kBlue ? "blue" : "yellow"))
      out.insert(seg["label"]);
  }
  return out;
}

TEST(TeamPlay, EachTeamPlaysItsOwnSettings) {
  testing::TempDir dir;
  MatchParams p;
  p.duration = 30;
  p.seed = 4;
  p.yellow_play.press_rate = 0.0;  // always blocks, marks
  p.blue_play.press_rate = 1.0;    // always presses, no marking
  p.blue_play.marking = false;
  ASSERT_TRUE(
      run_match(p, skills::SkillsConfig::defaults(), dir.file("m.log"), dir.file("m.json")).ok());
  const auto yellow = labels_of(dir.file("m.json"), TeamColor::kYellow);
  const auto blue = labels_of(dir.file("m.json"), TeamColor::kBlue);
  EXPECT_TRUE(yellow.count("block"));
  EXPECT_TRUE(yellow.count("mark"));
  EXPECT_FALSE(blue.count("block"));
  EXPECT_FALSE(blue.count("mark"));
  EXPECT_TRUE(blue.count("press"));  // closing down before a tackle
  EXPECT_FALSE(yellow.count("press"));
}

// The free-kick distance reaches the controllers: without it the match plays differently
// (the defenders go for the placed ball at once). Pressing shows as its own label.
TEST(TeamPlay, TheFreeKickDistanceChangesHowAMatchIsPlayed) {
  testing::TempDir dir;
  MatchParams p;
  p.duration = 60;
  p.seed = 3;
  ASSERT_TRUE(
      run_match(p, skills::SkillsConfig::defaults(), dir.file("m.log"), dir.file("m.json")).ok());
  std::ifstream in(dir.file("m.json"));
  const auto truth = nlohmann::json::parse(in);
  ASSERT_FALSE(truth["referee_calls"].empty());  // the match had restarts
  MatchParams off = p;
  off.yellow_play.free_kick_distance = 0.0;
  off.blue_play.free_kick_distance = 0.0;
  ASSERT_TRUE(
      run_match(off, skills::SkillsConfig::defaults(), dir.file("o.log"), dir.file("o.json")).ok());
  std::ifstream a(dir.file("m.json")), b(dir.file("o.json"));
  const std::string sa((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string sb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  EXPECT_NE(sa, sb);
}

}  // namespace
}  // namespace skillscope::sim
