#include "analyzers/compare/frame_fanout.h"

#include <algorithm>

namespace skillscope::analyzers {

FrameFanout::FrameFanout(std::size_t consumers, std::size_t capacity)
    : cursor_(consumers, 0), capacity_(std::max<std::size_t>(1, capacity)) {}

void FrameFanout::push(const world::WorldFrame& frame) {
  auto f = std::make_shared<const world::WorldFrame>(frame);
  std::unique_lock lock(mu_);
  has_space_.wait(lock, [&] { return frames_.size() < capacity_; });
  frames_.push_back(std::move(f));
  has_frame_.notify_all();
}

void FrameFanout::close() {
  std::lock_guard lock(mu_);
  closed_ = true;
  has_frame_.notify_all();
}

bool FrameFanout::next(std::size_t c, world::WorldFrame& out) {
  std::shared_ptr<const world::WorldFrame> f;
  {
    std::unique_lock lock(mu_);
    has_frame_.wait(lock, [&] { return closed_ || cursor_[c] < base_ + frames_.size(); });
    if (cursor_[c] >= base_ + frames_.size()) return false;
    f = frames_[cursor_[c] - base_];
    ++cursor_[c];
    drop_read();
  }
  out = *f;
  return true;
}

void FrameFanout::drop_read() {
  const std::uint64_t slowest = *std::min_element(cursor_.begin(), cursor_.end());
  bool dropped = false;
  while (!frames_.empty() && base_ < slowest) {
    frames_.pop_front();
    ++base_;
    dropped = true;
  }
  if (dropped) has_space_.notify_all();
}

}  // namespace skillscope::analyzers
