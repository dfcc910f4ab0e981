// The decision of one frame among rows kept in frame order: the replay session's and the
// variant run's, both in a ChunkedStore.
#pragma once

#include <cstdint>
#include <optional>

#include "core/skills/decision_run.h"

namespace skillscope::replay {

// The first row of frame `frame_index` (binary search), or nullopt. `Rows`: size() and
// operator[], rows sorted by frame_index.
template <typename Rows>
std::optional<skills::DecisionRow> decision_of_frame(const Rows& rows, std::uint64_t frame_index) {
  std::size_t lo = 0, hi = rows.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (rows[mid].frame_index < frame_index)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo == rows.size() || rows[lo].frame_index != frame_index) return std::nullopt;
  return rows[lo];
}

}  // namespace skillscope::replay
