// Every wire enum the world translates, against its domain value: the referee's stages
// and commands (whose domain values are the wire values), the game event types the
// analyzers act on, and the teams (core/world/game_events.h).
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "core/world/game_events.h"
#include "core/world/referee_state.h"
#include "core/world/world_frame.h"
#include "ssl_gc_common.pb.h"
#include "ssl_gc_game_event.pb.h"
#include "ssl_gc_referee_message.pb.h"

namespace skillscope::testing {
namespace {

using world::Command;
using world::Stage;

TEST(WireEnums, EveryRefereeStageHasTheWireValue) {
  const std::vector<std::pair<Stage, Referee::Stage>> table = {
      {Stage::kNormalFirstHalfPre, Referee::NORMAL_FIRST_HALF_PRE},
      {Stage::kNormalFirstHalf, Referee::NORMAL_FIRST_HALF},
      {Stage::kNormalHalfTime, Referee::NORMAL_HALF_TIME},
      {Stage::kNormalSecondHalfPre, Referee::NORMAL_SECOND_HALF_PRE},
      {Stage::kNormalSecondHalf, Referee::NORMAL_SECOND_HALF},
      {Stage::kExtraTimeBreak, Referee::EXTRA_TIME_BREAK},
      {Stage::kExtraFirstHalfPre, Referee::EXTRA_FIRST_HALF_PRE},
      {Stage::kExtraFirstHalf, Referee::EXTRA_FIRST_HALF},
      {Stage::kExtraHalfTime, Referee::EXTRA_HALF_TIME},
      {Stage::kExtraSecondHalfPre, Referee::EXTRA_SECOND_HALF_PRE},
      {Stage::kExtraSecondHalf, Referee::EXTRA_SECOND_HALF},
      {Stage::kPenaltyShootoutBreak, Referee::PENALTY_SHOOTOUT_BREAK},
      {Stage::kPenaltyShootout, Referee::PENALTY_SHOOTOUT},
      {Stage::kPostGame, Referee::POST_GAME},
  };
  for (const auto& [domain, wire] : table) {
    EXPECT_EQ(static_cast<int>(domain), static_cast<int>(wire)) << Referee::Stage_Name(wire);
    EXPECT_EQ(world::stage_name(domain), Referee::Stage_Name(wire));
  }
  EXPECT_EQ(static_cast<int>(table.size()), Referee::Stage_ARRAYSIZE);
}

TEST(WireEnums, EveryRefereeCommandHasTheWireValue) {
  const std::vector<std::pair<Command, Referee::Command>> table = {
      {Command::kHalt, Referee::HALT},
      {Command::kStop, Referee::STOP},
      {Command::kNormalStart, Referee::NORMAL_START},
      {Command::kForceStart, Referee::FORCE_START},
      {Command::kPrepareKickoffYellow, Referee::PREPARE_KICKOFF_YELLOW},
      {Command::kPrepareKickoffBlue, Referee::PREPARE_KICKOFF_BLUE},
      {Command::kPreparePenaltyYellow, Referee::PREPARE_PENALTY_YELLOW},
      {Command::kPreparePenaltyBlue, Referee::PREPARE_PENALTY_BLUE},
      {Command::kDirectFreeYellow, Referee::DIRECT_FREE_YELLOW},
      {Command::kDirectFreeBlue, Referee::DIRECT_FREE_BLUE},
      {Command::kIndirectFreeYellow, Referee::INDIRECT_FREE_YELLOW},
      {Command::kIndirectFreeBlue, Referee::INDIRECT_FREE_BLUE},
      {Command::kTimeoutYellow, Referee::TIMEOUT_YELLOW},
      {Command::kTimeoutBlue, Referee::TIMEOUT_BLUE},
      {Command::kGoalYellow, Referee::GOAL_YELLOW},
      {Command::kGoalBlue, Referee::GOAL_BLUE},
      {Command::kBallPlacementYellow, Referee::BALL_PLACEMENT_YELLOW},
      {Command::kBallPlacementBlue, Referee::BALL_PLACEMENT_BLUE},
  };
  for (const auto& [domain, wire] : table) {
    EXPECT_EQ(static_cast<int>(domain), static_cast<int>(wire)) << Referee::Command_Name(wire);
    EXPECT_EQ(world::command_name(domain), Referee::Command_Name(wire));
  }
  EXPECT_EQ(static_cast<int>(table.size()), Referee::Command_ARRAYSIZE);
}

TEST(WireEnums, GameEventTypesTheAnalyzersUseHaveTheWireValues) {
  EXPECT_EQ(world::game_event::kBallLeftFieldTouchLine, GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  EXPECT_EQ(world::game_event::kBallLeftFieldGoalLine, GameEvent::BALL_LEFT_FIELD_GOAL_LINE);
  EXPECT_EQ(world::game_event::kGoal, GameEvent::GOAL);
  EXPECT_EQ(world::game_event::kPossibleGoal, GameEvent::POSSIBLE_GOAL);
  EXPECT_EQ(world::game_event::kInvalidGoal, GameEvent::INVALID_GOAL);
}

TEST(WireEnums, GameEventTeamsAreYellowOneAndBlueTwo) {
  // GameEventInfo::by_team keeps the wire value: 0 unknown, 1 yellow, 2 blue.
  EXPECT_EQ(static_cast<int>(UNKNOWN), 0);
  EXPECT_EQ(static_cast<int>(YELLOW), 1);
  EXPECT_EQ(static_cast<int>(BLUE), 2);
  EXPECT_EQ(world::team_name(world::TeamColor::kYellow), std::string("yellow"));
  EXPECT_EQ(world::team_name(world::TeamColor::kBlue), std::string("blue"));
}

TEST(WireEnums, GameEventTeamsTranslateBothWays) {
  EXPECT_EQ(world::team_from_wire(YELLOW), world::TeamColor::kYellow);
  EXPECT_EQ(world::team_from_wire(BLUE), world::TeamColor::kBlue);
  EXPECT_FALSE(world::team_from_wire(UNKNOWN).has_value());
  for (auto t : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    EXPECT_EQ(world::team_from_wire(world::wire_team(t)), t);
  }
  world::GameEventInfo goal;
  goal.type = GameEvent::GOAL;
  goal.by_team = BLUE;
  EXPECT_TRUE(world::is_goal(goal));
  EXPECT_EQ(world::event_team(goal), world::TeamColor::kBlue);
}

}  // namespace
}  // namespace skillscope::testing
