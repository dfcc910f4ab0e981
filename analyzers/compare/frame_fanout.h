// One stream of frames read once and handed to several consumers on their own threads,
// with a bounded number of frames in flight (the slowest consumer holds the reader back).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "core/world/world_frame.h"

namespace skillscope::analyzers {

class FrameFanout {
 public:
  FrameFanout(std::size_t consumers, std::size_t capacity);

  // Blocks while the slowest consumer is `capacity` frames behind.
  void push(const world::WorldFrame& frame);
  // No more frames: consumers see the end once they have read every frame pushed.
  void close();
  // Consumer `c`'s next frame into `out`; false at the end.
  bool next(std::size_t c, world::WorldFrame& out);

 private:
  void drop_read();  // with mu_ held

  std::mutex mu_;
  std::condition_variable has_space_, has_frame_;
  std::deque<std::shared_ptr<const world::WorldFrame>> frames_;
  std::uint64_t base_ = 0;  // sequence number of frames_.front()
  std::vector<std::uint64_t> cursor_;
  std::size_t capacity_;
  bool closed_ = false;
};

}  // namespace skillscope::analyzers
