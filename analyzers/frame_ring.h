// The last frames in arrival order, as a deque of them would hold them, but in slots that
// are copied into and reused: after the first few seconds a push allocates nothing (the
// slots' robot vectors and strings keep their storage). MatchAnalyzer's recent frames.
#pragma once

#include <cstddef>
#include <iterator>
#include <vector>

#include "core/world/world_frame.h"

namespace skillscope::analyzers {

class FrameRing {
 public:
  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = world::WorldFrame;
    using difference_type = std::ptrdiff_t;
    using pointer = const world::WorldFrame*;
    using reference = const world::WorldFrame&;
    const_iterator(const FrameRing* ring, std::size_t i) : ring_(ring), i_(i) {}
    reference operator*() const { return ring_->at(i_); }
    pointer operator->() const { return &ring_->at(i_); }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator==(const const_iterator& o) const { return i_ == o.i_; }

   private:
    const FrameRing* ring_;
    std::size_t i_;
  };

  void push_back(const world::WorldFrame& f) {
    if (count_ == slots_.size()) {
      // Full: grow, after turning the ring so that the oldest frame is first.
      std::vector<world::WorldFrame> grown;
      grown.reserve(slots_.empty() ? 16 : 2 * slots_.size());
      for (std::size_t i = 0; i < count_; ++i) grown.push_back(std::move(slots_[slot(i)]));
      grown.resize(grown.capacity());
      slots_.swap(grown);
      head_ = 0;
    }
    slots_[slot(count_)] = f;
    ++count_;
  }
  void pop_front() {
    head_ = (head_ + 1) % slots_.size();
    --count_;
  }
  void clear() {
    head_ = 0;
    count_ = 0;
  }
  const world::WorldFrame& front() const { return at(0); }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, count_}; }

 private:
  std::size_t slot(std::size_t i) const { return (head_ + i) % slots_.size(); }
  const world::WorldFrame& at(std::size_t i) const { return slots_[slot(i)]; }

  std::vector<world::WorldFrame> slots_;
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace skillscope::analyzers
