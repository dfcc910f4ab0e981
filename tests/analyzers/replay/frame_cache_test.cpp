#include "analyzers/replay/frame_cache.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace skillscope::replay
