// Where a log segment starts by receive time: the one rule the log reader and a live
// recorder share, so that a stream fed live and the log it was recorded to agree.
#pragma once

#include <cstdint>
#include <optional>

#include "core/common/time.h"

namespace skillscope::log {

class SegmentDetector {
 public:
  // Feeds the next record's receive time and type (the index trailer is left out of the
  // time line). Returns the jump (receive time minus the latest before it, <= 0; zero when
  // there was none) when this record starts a new segment: after a repeated file header
  // (`after_header`), or when it is stamped more than kSegmentBackwardJumpNs before the
  // latest receive time of its segment.
  std::optional<Duration> observe(Timestamp time, std::int32_t type, bool after_header = false);
  // Forgets the time line (random access: no detection across a seek).
  void reset() { latest_.reset(); }

 private:
  std::optional<Timestamp> latest_;  // latest receive time in this segment
};

}  // namespace skillscope::log
