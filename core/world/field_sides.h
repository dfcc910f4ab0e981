// Which goal a team defends: the one rule, from the referee's flag or from where the team's
// keeper stands. skills::attacked_goal_side reads it frame by frame; analyzers::FieldSides
// remembers the flag and gathers the keeper's evidence over a log.
#pragma once

#include <optional>

#include "core/world/world_frame.h"

namespace skillscope::world {

// +1 when `team` defends the goal at positive x, -1 at negative x, given the referee's
// blue_on_positive_half.
inline int defended_side_given(bool blue_on_positive_half, TeamColor team) {
  return (team == TeamColor::kBlue) == blue_on_positive_half ? 1 : -1;
}

// The side of the referee's goalkeeper of `team` in this frame, when the referee is known,
// the keeper is seen and it stands in its outer third (|x| > length / 6): a keeper near
// the centre line says nothing.
std::optional<int> defended_side_by_keeper(const WorldFrame& frame, TeamColor team);

}  // namespace skillscope::world
