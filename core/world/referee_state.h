// Referee state as the analyses need it, decoded from Referee messages. No protobuf types.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/time.h"

namespace skillscope::world {

// Values match the wire enums of ssl-protocol.md section 4.
enum class Stage : int { kNormalFirstHalfPre = 0, kNormalFirstHalf = 1, kNormalHalfTime = 2,
  kNormalSecondHalfPre = 3, kNormalSecondHalf = 4, kExtraTimeBreak = 5, kExtraFirstHalfPre = 6,
  kExtraFirstHalf = 7, kExtraHalfTime = 8, kExtraSecondHalfPre = 9, kExtraSecondHalf = 10,
  kPenaltyShootoutBreak = 11, kPenaltyShootout = 12, kPostGame = 13 };

enum class Command : int { kHalt = 0, kStop = 1, kNormalStart = 2, kForceStart = 3,
  kPrepareKickoffYellow = 4, kPrepareKickoffBlue = 5, kPreparePenaltyYellow = 6,
  kPreparePenaltyBlue = 7, kDirectFreeYellow = 8, kDirectFreeBlue = 9, kIndirectFreeYellow = 10,
  kIndirectFreeBlue = 11, kTimeoutYellow = 12, kTimeoutBlue = 13, kGoalYellow = 14,
  kGoalBlue = 15, kBallPlacementYellow = 16, kBallPlacementBlue = 17 };

struct TeamInfo {
  std::string name;
  std::uint32_t score = 0;
  std::uint32_t goalkeeper = 0;
  std::uint32_t red_cards = 0, yellow_cards = 0;
};

// A game event the analyzers use (ball left the field, goals); others keep type only.
struct GameEventInfo {
  int type = 0;          // GameEvent.Type wire value
  int by_team = 0;       // 0 unknown, 1 yellow, 2 blue
  std::optional<std::uint32_t> by_bot;
  bool has_location = false;
  double x = 0, y = 0;   // m
  Timestamp received;    // when the referee message carrying it first arrived
};

struct RefereeState {
  bool known = false;  // false until the first referee message
  Stage stage = Stage::kNormalFirstHalfPre;
  Command command = Command::kHalt;
  std::uint32_t command_counter = 0;
  Timestamp command_time;  // receiver time of the message that changed the command
  // True while the ball is in play: after NORMAL_START, FORCE_START or a free kick,
  // until STOP, HALT, a timeout, a goal or another stoppage.
  bool running = false;
  TeamInfo yellow, blue;
  std::optional<bool> blue_on_positive_half;
  std::vector<GameEventInfo> new_events;  // events first seen in this frame's referee update
};

}  // namespace skillscope::world
