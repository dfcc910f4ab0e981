// Reading a game event in domain terms: which team it names and whether it is a goal.
// GameEventInfo keeps the wire values (they key the deduplication and `frames --json`
// prints them); the analyzers and the simulator go through these functions instead.
#pragma once

#include <optional>

#include "core/world/referee_state.h"
#include "core/world/world_frame.h"

namespace skillscope::world {

// GameEventInfo::by_team on the wire: 0 unknown, 1 yellow, 2 blue (ssl_gc_common.proto Team).
inline std::optional<TeamColor> team_from_wire(int by_team) {
  if (by_team == 1) return TeamColor::kYellow;
  if (by_team == 2) return TeamColor::kBlue;
  return std::nullopt;
}
inline int wire_team(TeamColor t) { return t == TeamColor::kYellow ? 1 : 2; }

inline std::optional<TeamColor> event_team(const GameEventInfo& e) {
  return team_from_wire(e.by_team);
}
inline bool is_goal(const GameEventInfo& e) { return e.type == game_event::kGoal; }

}  // namespace skillscope::world
