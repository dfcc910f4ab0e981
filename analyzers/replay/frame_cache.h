// Every frame of a log kept in memory in a compact form, for random access in O(1): the
// replay's seek (docs/gui.md says why a frame cache and not world-model snapshots).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "analyzers/replay/chunked_store.h"
#include "core/common/time.h"
#include "core/world/world_frame.h"

namespace skillscope::replay {

// Not thread-safe: the session guards it. Frames are stored in production order; the
// referee state and field geometry are shared by the frames between two changes.
class FrameCache {
 public:
  void append(const world::WorldFrame& frame);
  // Allocates what appending `frame` needs ahead (outside the readers' lock; one writer).
  void prepare(const world::WorldFrame& frame);
  std::size_t size() const { return slots_.size(); }
  bool empty() const { return slots_.empty(); }

  // Frame i exactly as the world stream produced it.
  void frame(std::size_t i, world::WorldFrame& out) const;
  world::WorldFrame frame(std::size_t i) const;
  Timestamp time(std::size_t i) const { return slots_[i].time; }
  bool ball_seen(std::size_t i) const { return slots_[i].ball && slots_[i].ball->seen; }
  Eigen::Vector2d ball(std::size_t i) const {
    return slots_[i].ball ? slots_[i].ball->pos : Eigen::Vector2d::Zero();
  }
  const world::RefereeState& referee(std::size_t i) const { return referees_[slots_[i].referee]; }

  // The last frame whose receive time is at or before t: receive times may step back
  // (a camera's clock), so the search runs over their running maximum. The first frame
  // when t lies before it; nullopt when the cache is empty.
  std::optional<std::size_t> index_at(Timestamp t) const;

  // Heap bytes held (an estimate from element counts).
  std::size_t bytes() const;

 private:
  struct Slot {
    std::uint64_t index = 0;
    Timestamp time;
    Timestamp time_max;  // running maximum of time up to this frame
    double t_capture = 0;
    std::optional<world::BallState> ball;
    std::uint64_t robot_begin = 0;
    std::uint32_t robot_count = 0;
    std::uint32_t referee = 0;
    std::uint32_t field = 0;
  };

  ChunkedStore<Slot, std::size_t{1} << 15> slots_;
  ChunkedStore<world::RobotState, std::size_t{1} << 16> robots_;
  ChunkedStore<world::RefereeState, 4096> referees_;  // about 10 a second: one per referee packet
  std::vector<world::FieldGeometry> fields_;
};

}  // namespace skillscope::replay
