// Which goal each team defends: from the referee flag, else from where its keeper stands
// (since the last half began: the teams switch sides at half time).
#pragma once

#include <array>
#include <optional>

#include "core/world/world_frame.h"

namespace skillscope::analyzers {

class FieldSides {
 public:
  void update(const world::WorldFrame& frame);
  // +1 when the team defends the goal at positive x, -1 at negative x; nullopt if unknown.
  std::optional<int> defended_side(world::TeamColor team) const;
  // The x sign of the goal the team attacks.
  std::optional<int> attacked_side(world::TeamColor team) const {
    auto d = defended_side(team);
    return d ? std::optional<int>(-*d) : std::nullopt;
  }

 private:
  std::optional<bool> blue_positive_;         // from the referee
  std::array<double, 2> keeper_x_sum_{0, 0};  // keeper positions seen, per team
  std::array<int, 2> keeper_samples_{0, 0};
  std::optional<world::Stage> stage_;  // the referee's last stage
};

}  // namespace skillscope::analyzers
