#include "analyzers/replay/frame_cache.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "tests/analyzers/replay/replay_test_support.h"

namespace skillscope::replay {
namespace {

world::WorldFrame frame_at(std::uint64_t index, std::int64_t ms) {
  world::WorldFrame f;
  f.index = index;
  f.time = Timestamp::from_ns(ms * 1'000'000);
  world::RobotState r;
  r.id = static_cast<std::uint32_t>(index % 7);
  r.pos = {0.1 * static_cast<double>(index), -0.2};
  f.robots = {r};
  return f;
}

TEST(FrameCache, GivesBackEveryFrameAsAppended) {
  FrameCache c;
  for (std::uint64_t i = 0; i < 50; ++i) {
    auto f = frame_at(i, static_cast<std::int64_t>(i) * 16);
    if (i % 3 == 0) f.ball = world::BallState{};
    f.referee.known = i > 10;
    f.referee.yellow.score = static_cast<std::uint32_t>(i / 20);
    c.append(f);
  }
  ASSERT_EQ(c.size(), 50u);
  for (std::uint64_t i = 0; i < 50; ++i) {
    auto expected = frame_at(i, static_cast<std::int64_t>(i) * 16);
    if (i % 3 == 0) expected.ball = world::BallState{};
    expected.referee.known = i > 10;
    expected.referee.yellow.score = static_cast<std::uint32_t>(i / 20);
    EXPECT_TRUE(testing::same_frame(c.frame(i), expected));
  }
}

TEST(FrameCache, IndexAtIsTheLastFrameAtOrBeforeTheTime) {
  FrameCache c;
  for (std::uint64_t i = 0; i < 10; ++i)
    c.append(frame_at(i, 100 + static_cast<std::int64_t>(i) * 10));
  auto ms = [](std::int64_t v) { return Timestamp::from_ns(v * 1'000'000); };
  EXPECT_EQ(*c.index_at(ms(0)), 0u);  // before the first frame
  EXPECT_EQ(*c.index_at(ms(100)), 0u);
  EXPECT_EQ(*c.index_at(ms(109)), 0u);
  EXPECT_EQ(*c.index_at(ms(110)), 1u);
  EXPECT_EQ(*c.index_at(ms(500)), 9u);  // past the end
}

TEST(FrameCache, ATimeThatStepsBackDoesNotMakeTheSearchGoBackwards) {
  FrameCache c;
  c.append(frame_at(0, 100));
  c.append(frame_at(1, 120));
  c.append(frame_at(2, 115));  // a camera behind the others
  c.append(frame_at(3, 130));
  auto ms = [](std::int64_t v) { return Timestamp::from_ns(v * 1'000'000); };
  EXPECT_EQ(*c.index_at(ms(117)), 0u);  // frame 2 is at 115 but comes after 120
  EXPECT_EQ(*c.index_at(ms(125)), 2u);
}

TEST(FrameCache, EmptyCacheHasNoIndex) {
  EXPECT_FALSE(FrameCache{}.index_at(Timestamp::from_ns(0)));
}

// The header's promise: one writer prepares outside the readers' lock and pushes under it,
// while readers take the lock for the elements and call bytes() as they like (ThreadSanitizer
// checks the build of this suite).
TEST(ChunkedStore, BytesMayBeReadWhileTheWriterPreparesOutsideTheLock) {
  ChunkedStore<std::uint64_t, 256> store;
  std::mutex mu;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t i = 0; i < 10000; ++i) {
      store.prepare(1);
      std::lock_guard lock(mu);
      store.push_back(i);
    }
    done = true;
  });
  std::size_t last_bytes = 0, last_size = 0;
  while (!done) {
    const std::size_t b = store.bytes();  // no lock
    EXPECT_GE(b, last_bytes);
    last_bytes = b;
    std::lock_guard lock(mu);
    const std::size_t n = store.size();
    EXPECT_GE(n, last_size);
    if (n > 0) {
      EXPECT_EQ(store[n - 1], n - 1);
    }
    last_size = n;
  }
  writer.join();
  EXPECT_EQ(store.size(), 10000u);
  // Every chunk counted, the spare prepared ahead included.
  EXPECT_GE(store.bytes(), 10000 * sizeof(std::uint64_t));
  EXPECT_LE(store.bytes(), (10000 / 256 + 2) * 256 * sizeof(std::uint64_t));
}

}  // namespace
}  // namespace skillscope::replay
