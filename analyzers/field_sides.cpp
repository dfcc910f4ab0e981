#include "analyzers/field_sides.h"

#include "core/world/field_sides.h"

namespace skillscope::analyzers {

void FieldSides::update(const world::WorldFrame& f) {
  if (f.referee.blue_on_positive_half) blue_positive_ = f.referee.blue_on_positive_half;
  if (!f.referee.known) return;
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    // Only a keeper inside its own half's outer third says which goal it guards.
    if (auto side = world::defended_side_by_keeper(f, team)) {
      keeper_x_sum_[static_cast<int>(team)] += *side;
      ++keeper_samples_[static_cast<int>(team)];
    }
  }
}

std::optional<int> FieldSides::defended_side(world::TeamColor team) const {
  if (blue_positive_) return world::defended_side_given(*blue_positive_, team);
  const int i = static_cast<int>(team);
  if (keeper_samples_[i] == 0 || keeper_x_sum_[i] == 0) return std::nullopt;
  return keeper_x_sum_[i] > 0 ? 1 : -1;
}

}  // namespace skillscope::analyzers
