// Referee state: the `running` rule, command changes and game events reported once.
#include "core/world/referee_tracker.h"

#include <gtest/gtest.h>

namespace skillscope::world {
namespace {

RefereeMessage msg(Command c, std::uint32_t counter, Stage s = Stage::kNormalFirstHalf) {
  RefereeMessage m;
  m.command = c;
  m.command_counter = counter;
  m.stage = s;
  return m;
}

GameEventInfo event(int type, int team) {
  GameEventInfo e;
  e.type = type;
  e.by_team = team;
  return e;
}

TEST(RefereeRunning, SetByStartsAndFreeKicksClearedByStoppages) {
  struct Step {
    Command c;
    bool running;
  };
  const Step steps[] = {{Command::kHalt, false},
                        {Command::kStop, false},
                        {Command::kPrepareKickoffBlue, false},
                        {Command::kNormalStart, true},
                        {Command::kStop, false},
                        {Command::kDirectFreeYellow, true},
                        {Command::kBallPlacementBlue, false},
                        {Command::kIndirectFreeBlue, true},
                        {Command::kTimeoutYellow, false},
                        {Command::kForceStart, true},
                        {Command::kGoalBlue, false},
                        {Command::kPreparePenaltyYellow, false},
                        {Command::kNormalStart, true},
                        {Command::kHalt, false}};
  RefereeTracker t;
  std::uint32_t counter = 0;
  for (const auto& s : steps) {
    ++counter;
    t.apply(msg(s.c, counter), Timestamp::from_ns(counter));
    EXPECT_EQ(t.state().running, s.running) << command_name(s.c);
    EXPECT_EQ(t.state().command, s.c);
  }
}

TEST(RefereeRunning, NeverDuringBreaks) {
  EXPECT_TRUE(is_running(Command::kNormalStart, Stage::kNormalFirstHalfPre));  // kick-off
  EXPECT_TRUE(is_running(Command::kForceStart, Stage::kPenaltyShootout));
  EXPECT_FALSE(is_running(Command::kForceStart, Stage::kNormalHalfTime));
  EXPECT_FALSE(is_running(Command::kNormalStart, Stage::kPostGame));
  EXPECT_FALSE(is_running(Command::kForceStart, Stage::kExtraTimeBreak));
}

TEST(RefereeTracker, CommandTimeChangesOnlyWithTheCounter) {
  RefereeTracker t;
  t.apply(msg(Command::kStop, 4), Timestamp::from_ns(100));
  EXPECT_TRUE(t.state().known);
  t.apply(msg(Command::kStop, 4), Timestamp::from_ns(200));
  EXPECT_EQ(t.state().command_time.ns(), 100);
  EXPECT_EQ(t.state().packet_time.ns(), 200);
  t.apply(msg(Command::kForceStart, 5), Timestamp::from_ns(300));
  EXPECT_EQ(t.state().command_time.ns(), 300);
  EXPECT_EQ(t.state().command, Command::kForceStart);
}

TEST(RefereeTracker, GameEventIsNewOnlyOnTheFrameItFirstAppears) {
  RefereeTracker t;
  RefereeMessage m = msg(Command::kStop, 1);
  m.events.push_back(event(game_event::kBallLeftFieldGoalLine, 1));
  t.apply(m, Timestamp::from_ns(10));
  t.apply(m, Timestamp::from_ns(20));  // still listed: not new
  auto first = t.take_frame_state();
  ASSERT_EQ(first.new_events.size(), 1u);
  EXPECT_EQ(first.new_events[0].type, game_event::kBallLeftFieldGoalLine);
  EXPECT_EQ(first.new_events[0].received.ns(), 10);
  t.apply(m, Timestamp::from_ns(30));
  EXPECT_TRUE(t.take_frame_state().new_events.empty());
  m.events.push_back(event(game_event::kPossibleGoal, 2));
  t.apply(m, Timestamp::from_ns(40));
  auto third = t.take_frame_state();
  ASSERT_EQ(third.new_events.size(), 1u);
  EXPECT_EQ(third.new_events[0].type, game_event::kPossibleGoal);
}

TEST(RefereeTracker, EventsWithIdsAreTrackedById) {
  RefereeTracker t;
  RefereeMessage m = msg(Command::kStop, 1);
  GameEventInfo g = event(game_event::kGoal, 2);
  g.id = "abc";
  m.events.push_back(g);
  t.apply(m, Timestamp::from_ns(1));
  m.events[0].has_location = true;  // the same event, refined by the controller
  m.events[0].x = 4.5;
  t.apply(m, Timestamp::from_ns(2));
  EXPECT_EQ(t.take_frame_state().new_events.size(), 1u);
}

TEST(RefereeTracker, KeepsTeamsScoresGoalkeepersAndSide) {
  RefereeTracker t;
  RefereeMessage m = msg(Command::kStop, 1);
  m.yellow.name = "ER-Force";
  m.yellow.score = 2;
  m.blue.name = "TIGERs";
  m.blue.goalkeeper = 1;
  m.blue_on_positive_half = false;
  t.apply(m, Timestamp::from_ns(1));
  const RefereeState s = t.take_frame_state();
  EXPECT_EQ(s.yellow.name, "ER-Force");
  EXPECT_EQ(s.yellow.score, 2u);
  EXPECT_EQ(s.blue.goalkeeper, 1u);
  ASSERT_TRUE(s.blue_on_positive_half.has_value());
  EXPECT_FALSE(*s.blue_on_positive_half);
  EXPECT_STREQ(stage_name(s.stage), "NORMAL_FIRST_HALF");
}

}  // namespace
}  // namespace skillscope::world
