// Referee state as the analyses need it, decoded from Referee messages. No protobuf types.
#pragma once

#include <cstdint>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/time.h"

namespace skillscope::world {

// Values match the wire enums of ssl-protocol.md section 4.
enum class Stage : int {
  kNormalFirstHalfPre = 0,
  kNormalFirstHalf = 1,
  kNormalHalfTime = 2,
  kNormalSecondHalfPre = 3,
  kNormalSecondHalf = 4,
  kExtraTimeBreak = 5,
  kExtraFirstHalfPre = 6,
  kExtraFirstHalf = 7,
  kExtraHalfTime = 8,
  kExtraSecondHalfPre = 9,
  kExtraSecondHalf = 10,
  kPenaltyShootoutBreak = 11,
  kPenaltyShootout = 12,
  kPostGame = 13
};

enum class Command : int {
  kHalt = 0,
  kStop = 1,
  kNormalStart = 2,
  kForceStart = 3,
  kPrepareKickoffYellow = 4,
  kPrepareKickoffBlue = 5,
  kPreparePenaltyYellow = 6,
  kPreparePenaltyBlue = 7,
  kDirectFreeYellow = 8,
  kDirectFreeBlue = 9,
  kIndirectFreeYellow = 10,
  kIndirectFreeBlue = 11,
  kTimeoutYellow = 12,
  kTimeoutBlue = 13,
  kGoalYellow = 14,
  kGoalBlue = 15,
  kBallPlacementYellow = 16,
  kBallPlacementBlue = 17
};

struct TeamInfo {
  std::string name;
  std::uint32_t score = 0;
  std::uint32_t goalkeeper = 0;
  std::uint32_t red_cards = 0, yellow_cards = 0;
  std::uint32_t timeouts = 0;  // timeouts left
  std::optional<std::uint32_t> max_allowed_bots;
  std::uint32_t fouls = 0;               // foul_counter
  std::uint32_t placement_failures = 0;  // ball_placement_failures
  bool operator==(const TeamInfo&) const = default;
};

// A game event the analyzers use (ball left the field, goals); others keep type only.
struct GameEventInfo {
  int type = 0;     // GameEvent.Type wire value
  int by_team = 0;  // 0 unknown, 1 yellow, 2 blue
  std::optional<std::uint32_t> by_bot;
  bool has_location = false;
  double x = 0, y = 0;                       // m
  Timestamp received;                        // when the referee message carrying it first arrived
  std::string id;                            // GameEvent.id when the controller sets one
  std::optional<Timestamp> created;          // GameEvent.created_timestamp
  std::optional<std::uint32_t> kicking_bot;  // goal events
  std::optional<Eigen::Vector2d> kick_location;  // goal events, m
  // The simulator's referee writes these; the log reader leaves them empty.
  std::optional<std::uint32_t> victim_bot;  // bot crash: the slower robot (by_bot the violator)
  std::optional<double> crash_speed;        // bot crash, m/s
  std::optional<double> time_taken;         // placement succeeded, s
  std::optional<double> precision;          // placement succeeded or failed: m off the spot
  bool operator==(const GameEventInfo&) const = default;
};

// Wire values of GameEvent.Type that the analyzers act on.
namespace game_event {
inline constexpr int kNoProgressInGame = 2;
inline constexpr int kPlacementFailed = 3;
inline constexpr int kPlacementSucceeded = 5;
inline constexpr int kBallLeftFieldTouchLine = 6;
inline constexpr int kBallLeftFieldGoalLine = 7;
inline constexpr int kGoal = 8;
inline constexpr int kBotCrashUnique = 22;
inline constexpr int kPossibleGoal = 39;
inline constexpr int kInvalidGoal = 42;
}  // namespace game_event

const char* stage_name(Stage s);      // wire name, e.g. "NORMAL_FIRST_HALF"
const char* command_name(Command c);  // wire name, e.g. "FORCE_START"

struct RefereeState {
  bool known = false;  // false until the first referee message
  Stage stage = Stage::kNormalFirstHalfPre;
  Command command = Command::kHalt;
  std::uint32_t command_counter = 0;
  Timestamp command_time;  // receiver time of the message that changed the command
  // True while the ball is in play (docs/world.md): set by NORMAL_START, FORCE_START,
  // DIRECT_FREE_* and INDIRECT_FREE_*; cleared by HALT, STOP, PREPARE_*, TIMEOUT_*,
  // GOAL_*, BALL_PLACEMENT_* and by any stage that is not a half or the shoot-out.
  bool running = false;
  Timestamp packet_time;  // receiver time of the latest referee message
  std::optional<std::int64_t> stage_time_left_us;
  std::optional<Command> next_command;
  std::optional<Eigen::Vector2d> designated_position;  // ball placement target, m
  TeamInfo yellow, blue;
  std::optional<bool> blue_on_positive_half;
  std::vector<GameEventInfo> new_events;  // events first seen in this frame's referee update
  bool operator==(const RefereeState&) const = default;
};

}  // namespace skillscope::world
