#include "analyzers/replay/frame_cache.h"

#include <algorithm>

namespace skillscope::replay {
namespace {

// Frames keep the referee's new_events only on the frame that first saw them, so a state
// with events is never shared with the next frame.
template <typename Pool, typename T>
std::uint32_t shared_or_new(Pool& pool, const T& value) {
  if (pool.empty() || !(pool.back() == value)) pool.push_back(value);
  return static_cast<std::uint32_t>(pool.size() - 1);
}

}  // namespace

void FrameCache::prepare(const world::WorldFrame& frame) {
  slots_.prepare(1);
  robots_.prepare(frame.robots.size());
  referees_.prepare(1);
}

void FrameCache::append(const world::WorldFrame& frame) {
  Slot s;
  s.index = frame.index;
  s.time = frame.time;
  s.time_max = slots_.empty() ? frame.time : std::max(slots_.back().time_max, frame.time);
  s.t_capture = frame.t_capture;
  s.ball = frame.ball;
  s.robot_begin = robots_.size();
  s.robot_count = static_cast<std::uint32_t>(frame.robots.size());
  for (const auto& r : frame.robots) robots_.push_back(r);
  s.referee = shared_or_new(referees_, frame.referee);
  s.field = shared_or_new(fields_, frame.field);
  slots_.push_back(s);
}

void FrameCache::frame(std::size_t i, world::WorldFrame& out) const {
  const Slot& s = slots_[i];
  out.index = s.index;
  out.time = s.time;
  out.t_capture = s.t_capture;
  out.ball = s.ball;
  out.robots.resize(s.robot_count);
  for (std::uint32_t k = 0; k < s.robot_count; ++k) out.robots[k] = robots_[s.robot_begin + k];
  out.referee = referees_[s.referee];
  out.field = fields_[s.field];
}

world::WorldFrame FrameCache::frame(std::size_t i) const {
  world::WorldFrame f;
  frame(i, f);
  return f;
}

std::optional<std::size_t> FrameCache::index_at(Timestamp t) const {
  if (slots_.empty()) return std::nullopt;
  // The first slot whose running maximum passes t; the frame before it is shown.
  std::size_t lo = 0, hi = slots_.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (t < slots_[mid].time_max)
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo == 0 ? 0 : lo - 1;
}

std::size_t FrameCache::bytes() const {
  std::size_t n = slots_.bytes() + robots_.bytes() + fields_.size() * sizeof(world::FieldGeometry);
  n += referees_.bytes();
  for (std::size_t i = 0; i < referees_.size(); ++i) {
    const auto& r = referees_[i];
    n += r.yellow.name.capacity() + r.blue.name.capacity() +
         r.new_events.capacity() * sizeof(world::GameEventInfo);
  }
  return n;
}

}  // namespace skillscope::replay
