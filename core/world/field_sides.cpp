#include "core/world/field_sides.h"

#include <cmath>

namespace skillscope::world {

std::optional<int> defended_side_by_keeper(const WorldFrame& f, TeamColor team) {
  if (!f.referee.known) return std::nullopt;
  const std::uint32_t keeper =
      team == TeamColor::kYellow ? f.referee.yellow.goalkeeper : f.referee.blue.goalkeeper;
  const auto r = f.robot(team, keeper);
  if (!r || std::abs((*r)->pos.x()) <= f.field.length / 6) return std::nullopt;
  return (*r)->pos.x() > 0 ? 1 : -1;
}

}  // namespace skillscope::world
