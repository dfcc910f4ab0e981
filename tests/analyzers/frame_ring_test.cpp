#include "analyzers/frame_ring.h"

#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "tests/support/frame_builder.h"

namespace skillscope::analyzers {
namespace {

using testing::FrameBuilder;

// Random pushes and pops, growing past its first slots and wrapping around: the ring
// holds what a deque would, in the same order, robots included.
TEST(FrameRing, HoldsWhatADequeHoldsThroughGrowthAndWrapAround) {
  FrameRing ring;
  std::deque<world::WorldFrame> model;
  std::mt19937 rng(3);
  for (std::uint64_t i = 0; i < 3000; ++i) {
    FrameBuilder b({0, 0}, i);
    for (std::uint32_t k = 0; k < i % 4; ++k) b.blue(k, {static_cast<double>(i), 0});
    ring.push_back(b.build());
    model.push_back(b.build());
    // Mostly a steady window, with bursts that grow it and drains that empty it.
    const unsigned r = rng() % 10;
    const std::size_t keep = r < 7 ? 20 : r < 9 ? 200 : 0;
    while (model.size() > keep && !model.empty()) {
      ring.pop_front();
      model.pop_front();
    }
    ASSERT_EQ(ring.size(), model.size());
    if (i % 500 == 0) {
      ring.clear();
      model.clear();
    }
    std::size_t j = 0;
    for (const auto& f : ring) {
      ASSERT_EQ(f.index, model[j].index);
      ASSERT_EQ(f.robots.size(), model[j].robots.size());
      ++j;
    }
    ASSERT_EQ(j, model.size());
    if (!model.empty()) EXPECT_EQ(ring.front().index, model.front().index);
  }
}

}  // namespace
}  // namespace skillscope::analyzers
