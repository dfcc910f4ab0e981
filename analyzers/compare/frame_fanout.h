// One stream of frames read once and handed to several consumers on their own threads,
// with a bounded number of frames in flight (the slowest consumer holds the reader back).
// The frames live in a ring of `capacity` slots that are copied into, so that after the
// first lap neither side allocates (the slots' and the consumers' vectors and strings keep
// their storage); frames are published and released in batches, so the lock is taken once
// per batch rather than per frame.
#pragma once

#include <condition_variable>
#include <cstdint>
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
  void publish();                   // the producer's written frames, to the consumers
  std::uint64_t space_end() const;  // with mu_ held: the sequence number writes stop at

  std::vector<world::WorldFrame> slots_;  // frame with sequence number s in slots_[s % size]
  // The producer's own: frames written to slots, and how far it may write without asking.
  std::uint64_t written_ = 0, writable_until_ = 0;
  // Each consumer's own: its next frame, and the end of the batch it holds.
  std::vector<std::uint64_t> next_, held_until_;

  std::mutex mu_;
  std::condition_variable has_space_, has_frame_;
  std::uint64_t published_ = 0;          // frames consumers may read (written by the producer)
  std::vector<std::uint64_t> released_;  // per consumer: every frame before it is read
  bool closed_ = false;
};

}  // namespace skillscope::analyzers
