#include "core/world/world_frame.h"

#include <algorithm>

namespace skillscope::world {

std::vector<const RobotState*> WorldFrame::team(TeamColor c) const {
  std::vector<const RobotState*> out;
  for (const auto& r : robots) {
    if (r.team == c) out.push_back(&r);
  }
  return out;
}

std::optional<const RobotState*> WorldFrame::robot(TeamColor c, std::uint32_t id) const {
  // robots is sorted by (team, id): binary search.
  const RobotId want{c, id};
  auto it =
      std::lower_bound(robots.begin(), robots.end(), want,
                       [](const RobotState& r, const RobotId& w) { return r.robot_id() < w; });
  if (it == robots.end() || it->robot_id() != want) return std::nullopt;
  return &*it;
}

}  // namespace skillscope::world
