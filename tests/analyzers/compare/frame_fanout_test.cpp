#include "analyzers/compare/frame_fanout.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "tests/support/frame_builder.h"

namespace skillscope::analyzers {
namespace {

using testing::FrameBuilder;

// Many laps of a small ring, one consumer slow: every consumer reads every frame, in
// order and whole (robots included), and the end after the last one.
TEST(FrameFanout, EveryConsumerReadsEveryFrameInOrderThroughASmallRing) {
  constexpr int kFrames = 2000;
  FrameFanout fanout(3, 32);
  std::vector<std::vector<std::uint64_t>> seen(3);
  std::vector<int> robot_errors(3, 0);
  std::vector<std::thread> consumers;
  for (std::size_t c = 0; c < 3; ++c) {
    consumers.emplace_back([&, c] {
      world::WorldFrame f;
      while (fanout.next(c, f)) {
        seen[c].push_back(f.index);
        // Frame i has i % 5 + 1 robots, robot k at x = k: a torn copy would show.
        if (f.robots.size() != f.index % 5 + 1) ++robot_errors[c];
        for (std::size_t k = 0; k < f.robots.size(); ++k)
          robot_errors[c] += f.robots[k].pos.x() != static_cast<double>(k);
        if (c == 0 && f.index % 97 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  }
  for (int i = 0; i < kFrames; ++i) {
    FrameBuilder b({0, 0}, static_cast<std::uint64_t>(i));
    for (int k = 0; k <= i % 5; ++k)
      b.yellow(static_cast<std::uint32_t>(k), {static_cast<double>(k), 0});
    fanout.push(b.build());
  }
  fanout.close();
  for (auto& t : consumers) t.join();
  for (std::size_t c = 0; c < 3; ++c) {
    ASSERT_EQ(seen[c].size(), static_cast<std::size_t>(kFrames)) << "consumer " << c;
    for (int i = 0; i < kFrames; ++i) EXPECT_EQ(seen[c][i], static_cast<std::uint64_t>(i));
    EXPECT_EQ(robot_errors[c], 0) << "consumer " << c;
  }
}

TEST(FrameFanout, AConsumerOfAnEmptyStreamSeesTheEnd) {
  FrameFanout fanout(2, 64);
  std::thread t([&] {
    world::WorldFrame f;
    EXPECT_FALSE(fanout.next(1, f));
  });
  fanout.close();
  t.join();
  world::WorldFrame f;
  EXPECT_FALSE(fanout.next(0, f));
}

}  // namespace
}  // namespace skillscope::analyzers
