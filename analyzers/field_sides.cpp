#include "analyzers/field_sides.h"

namespace skillscope::analyzers {

void FieldSides::update(const world::WorldFrame& f) {
  if (f.referee.blue_on_positive_half) blue_positive_ = f.referee.blue_on_positive_half;
  if (!f.referee.known) return;
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    const auto keeper_id = team == world::TeamColor::kYellow ? f.referee.yellow.goalkeeper : f.referee.blue.goalkeeper;
    if (auto r = f.robot(team, keeper_id)) {
      // Only a keeper inside its own half's outer third says which goal it guards.
      if (std::abs((*r)->pos.x()) > f.field.length / 6) {
        keeper_x_sum_[static_cast<int>(team)] += (*r)->pos.x() > 0 ? 1.0 : -1.0;
        ++keeper_samples_[static_cast<int>(team)];
      }
    }
  }
}

std::optional<int> FieldSides::defended_side(world::TeamColor team) const {
  if (blue_positive_) {
    const bool blue = team == world::TeamColor::kBlue;
    return (blue == *blue_positive_) ? 1 : -1;
  }
  const int i = static_cast<int>(team);
  if (keeper_samples_[i] == 0 || keeper_x_sum_[i] == 0) return std::nullopt;
  return keeper_x_sum_[i] > 0 ? 1 : -1;
}

}  // namespace skillscope::analyzers
