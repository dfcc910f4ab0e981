// One stream of frames read once and handed to several consumers on their own threads,
// with a bounded number of frames in flight (the slowest consumer holds the reader back).
// Frames move in batches, so the lock is taken once per batch rather than per frame.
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

  // Blocks while the slowest consumer is `capacity` frames behind. Call from one thread.
  void push(const world::WorldFrame& frame);
  // No more frames: consumers see the end once they have read every frame pushed.
  void close();
  // Consumer `c`'s next frame into `out`; false at the end. One thread per consumer.
  bool next(std::size_t c, world::WorldFrame& out);

 private:
  using FramePtr = std::shared_ptr<const world::WorldFrame>;
  void flush();      // the producer's pending frames into the queue
  void drop_read();  // with mu_ held

  std::vector<FramePtr> pending_;             // the producer's, not yet queued
  std::vector<std::vector<FramePtr>> taken_;  // per consumer, taken from the queue
  std::vector<std::size_t> taken_at_;         // per consumer, the next of taken_

  std::mutex mu_;
  std::condition_variable has_space_, has_frame_;
  std::deque<FramePtr> frames_;
  std::uint64_t base_ = 0;  // sequence number of frames_.front()
  std::vector<std::uint64_t> cursor_;
  std::size_t capacity_;
  bool closed_ = false;
};

}  // namespace skillscope::analyzers
