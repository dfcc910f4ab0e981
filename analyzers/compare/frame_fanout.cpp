#include "analyzers/compare/frame_fanout.h"

#include <algorithm>

namespace skillscope::analyzers {
namespace {

constexpr std::size_t kBatch = 32;

}  // namespace

FrameFanout::FrameFanout(std::size_t consumers, std::size_t capacity)
    : slots_(std::max<std::size_t>(kBatch, capacity)),
      writable_until_(slots_.size()),
      next_(consumers, 0),
      held_until_(consumers, 0),
      released_(consumers, 0) {}

std::uint64_t FrameFanout::space_end() const {
  const std::uint64_t slowest =
      released_.empty() ? written_ : *std::min_element(released_.begin(), released_.end());
  return slowest + slots_.size();
}

void FrameFanout::publish() {
  std::lock_guard lock(mu_);
  published_ = written_;
  writable_until_ = space_end();
  has_frame_.notify_all();
}

void FrameFanout::push(const world::WorldFrame& frame) {
  if (written_ == writable_until_) {
    // The ring is full as far as we know: hand over what is written, wait for a slot.
    std::unique_lock lock(mu_);
    published_ = written_;
    has_frame_.notify_all();
    has_space_.wait(lock, [&] { return space_end() > written_; });
    writable_until_ = space_end();
  }
  // No consumer reads this slot: its previous frame was released by every one.
  slots_[written_ % slots_.size()] = frame;
  ++written_;
  if (written_ - published_ >= kBatch) publish();
}

void FrameFanout::close() {
  std::lock_guard lock(mu_);
  published_ = written_;
  closed_ = true;
  has_frame_.notify_all();
}

bool FrameFanout::next(std::size_t c, world::WorldFrame& out) {
  if (next_[c] == held_until_[c]) {
    // The held batch is read: release it and take the next one.
    std::unique_lock lock(mu_);
    released_[c] = next_[c];
    has_space_.notify_one();
    has_frame_.wait(lock, [&] { return closed_ || published_ > next_[c]; });
    held_until_[c] = std::min<std::uint64_t>(published_, next_[c] + kBatch);
    if (next_[c] == held_until_[c]) return false;
  }
  out = slots_[next_[c] % slots_.size()];
  ++next_[c];
  return true;
}

}  // namespace skillscope::analyzers
