// An append-only array in large fixed chunks: no element ever moves, growth never copies,
// and each chunk asks the kernel for transparent huge pages, so an hour of frames costs a
// few hundred page faults instead of a hundred thousand.
//
// Threads: one writer calls prepare() and push_back(); readers of the elements and of
// size() take the lock the writer holds around push_back() (prepare() runs outside it).
// bytes() may be called from any thread at any time, with or without that lock.
#pragma once

#include <sys/mman.h>

#include <atomic>
#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace skillscope::replay {

template <typename T, std::size_t kChunk>
class ChunkedStore {
 public:
  void push_back(const T& v) {
    if (size_ == chunks_.size() * kChunk) {
      if (!spare_) spare_ = new_chunk();
      chunks_.push_back(std::move(spare_));
    }
    chunks_[size_ / kChunk].get()[size_ % kChunk] = v;
    ++size_;
  }
  T& operator[](std::size_t i) { return chunks_[i / kChunk].get()[i % kChunk]; }
  const T& operator[](std::size_t i) const { return chunks_[i / kChunk].get()[i % kChunk]; }
  const T& back() const { return (*this)[size_ - 1]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // Heap bytes of the chunks allocated, the spare included: an atomic count, since the spare
  // is allocated outside the readers' lock.
  std::size_t bytes() const {
    return allocated_.load(std::memory_order_relaxed) * kChunk * sizeof(T);
  }
  // Allocates the next chunk ahead, so that a writer can do it outside the lock its readers
  // take: push_back then only moves a pointer. For the one writer, between its pushes; it
  // touches nothing a reader reads but the count bytes() loads.
  void prepare(std::size_t more) {
    if (!spare_ && size_ + more > chunks_.size() * kChunk) spare_ = new_chunk();
  }

 private:
  static constexpr std::size_t kAlign = std::size_t{2} << 20;  // one huge page
  struct Free {
    void operator()(T* p) const {
      for (std::size_t i = 0; i < kChunk; ++i) p[i].~T();
      ::operator delete (static_cast<void*>(p), std::align_val_t{kAlign});
    }
  };
  using Chunk = std::unique_ptr<T, Free>;
  Chunk new_chunk() {
    const std::size_t bytes = kChunk * sizeof(T);
    void* raw = ::operator new (bytes, std::align_val_t{kAlign});
    madvise(raw, bytes, MADV_HUGEPAGE);  // advice only: failure costs speed, not correctness
    T* p = static_cast<T*>(raw);
    for (std::size_t i = 0; i < kChunk; ++i) new (p + i) T();
    allocated_.fetch_add(1, std::memory_order_relaxed);
    return Chunk(p);
  }
  std::vector<Chunk> chunks_;
  Chunk spare_;  // the writer's alone: readers never look at it
  std::size_t size_ = 0;
  std::atomic<std::size_t> allocated_{0};  // chunks_ and spare_
};

}  // namespace skillscope::replay
