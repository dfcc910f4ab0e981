#include "analyzers/field_sides.h"

#include "core/world/field_sides.h"

namespace skillscope::analyzers {

void FieldSides::update(const world::WorldFrame& f) {
  if (f.referee.blue_on_positive_half) blue_positive_ = f.referee.blue_on_positive_half;
  if (!f.referee.known) return;
  // A new half (its *_PRE stage, or the half itself when a log skips that) may have the
  // teams on the other sides: what the keepers showed before no longer counts.
  const world::Stage stage = f.referee.stage;
  if (stage_ && *stage_ != stage) {
    switch (stage) {
      case world::Stage::kNormalSecondHalfPre:
      case world::Stage::kExtraFirstHalfPre:
      case world::Stage::kExtraSecondHalfPre:
      case world::Stage::kNormalSecondHalf:
      case world::Stage::kExtraFirstHalf:
      case world::Stage::kExtraSecondHalf:
        keeper_x_sum_ = {0, 0};
        keeper_samples_ = {0, 0};
        break;
      default: break;
    }
  }
  stage_ = stage;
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
