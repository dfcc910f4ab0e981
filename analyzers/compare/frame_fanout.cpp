#include "analyzers/compare/frame_fanout.h"

#include <algorithm>

namespace skillscope::analyzers {
namespace {

constexpr std::size_t kBatch = 32;

}  // namespace

FrameFanout::FrameFanout(std::size_t consumers, std::size_t capacity)
    : taken_(consumers),
      taken_at_(consumers, 0),
      cursor_(consumers, 0),
      capacity_(std::max<std::size_t>(kBatch, capacity)) {}

void FrameFanout::push(const world::WorldFrame& frame) {
  pending_.push_back(std::make_shared<const world::WorldFrame>(frame));
  if (pending_.size() >= kBatch) flush();
}

void FrameFanout::flush() {
  if (pending_.empty()) return;
  std::unique_lock lock(mu_);
  has_space_.wait(lock, [&] { return frames_.size() + pending_.size() <= capacity_; });
  for (auto& f : pending_) frames_.push_back(std::move(f));
  pending_.clear();
  has_frame_.notify_all();
}

void FrameFanout::close() {
  flush();
  std::lock_guard lock(mu_);
  closed_ = true;
  has_frame_.notify_all();
}

bool FrameFanout::next(std::size_t c, world::WorldFrame& out) {
  auto& mine = taken_[c];
  if (taken_at_[c] == mine.size()) {
    mine.clear();
    taken_at_[c] = 0;
    std::unique_lock lock(mu_);
    has_frame_.wait(lock, [&] { return closed_ || cursor_[c] < base_ + frames_.size(); });
    const std::uint64_t end = base_ + frames_.size();
    while (cursor_[c] < end && mine.size() < kBatch) mine.push_back(frames_[cursor_[c]++ - base_]);
    drop_read();
    if (mine.empty()) return false;
  }
  out = *mine[taken_at_[c]];
  mine[taken_at_[c]++].reset();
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
