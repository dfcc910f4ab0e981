#include "core/world/world_frame.h"

namespace skillscope::world {

std::vector<const RobotState*> WorldFrame::team(TeamColor c) const {
  std::vector<const RobotState*> out;
  for (const auto& r : robots)
    if (r.team == c) out.push_back(&r);
  return out;
}

std::optional<const RobotState*> WorldFrame::robot(TeamColor c, std::uint32_t id) const {
  for (const auto& r : robots)
    if (r.team == c && r.id == id) return &r;
  return std::nullopt;
}

}  // namespace skillscope::world
