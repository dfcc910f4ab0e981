#include "core/log/segment_detector.h"

#include "core/log/log_format.h"

namespace skillscope::log {

std::optional<Duration> SegmentDetector::observe(Timestamp time, std::int32_t type,
                                                 bool after_header) {
  const bool trailer = type == static_cast<std::int32_t>(MessageType::kIndex2021);
  std::optional<Duration> start;
  if (after_header) {
    start = latest_ ? time - *latest_ : Duration();
  } else if (!trailer && latest_ && time.ns() < latest_->ns() &&
             (*latest_ - time).ns() > kSegmentBackwardJumpNs) {
    start = time - *latest_;
  }
  if (start) latest_.reset();
  if (!trailer && (!latest_ || time > *latest_)) latest_ = time;
  return start;
}

}  // namespace skillscope::log
