#include "tests/analyzers/replay/replay_test_support.h"

#include "core/world/world_stream.h"

namespace skillscope::testing {
namespace {

::testing::AssertionResult differ(std::uint64_t frame, const std::string& what) {
  return ::testing::AssertionFailure() << "frame " << frame << ": " << what << " differs";
}

}  // namespace

std::vector<world::WorldFrame> linear_pass(const std::string& path, Timestamp* origin) {
  std::vector<world::WorldFrame> out;
  auto stream = world::WorldStream::open(path, world::WorldOptions{});
  EXPECT_TRUE(stream.ok());
  if (!stream) return out;
  stream->for_each([&](const world::WorldFrame& f) { out.push_back(f); });
  if (origin && stream->first_record_time()) *origin = *stream->first_record_time();
  return out;
}

::testing::AssertionResult same_frame(const world::WorldFrame& a, const world::WorldFrame& b) {
  const auto n = a.index;
  if (a.index != b.index) return differ(n, "index");
  if (a.time != b.time) return differ(n, "time");
  if (a.t_capture != b.t_capture) return differ(n, "t_capture");
  if (a.ball.has_value() != b.ball.has_value()) return differ(n, "ball presence");
  if (a.ball) {
    const auto &x = *a.ball, &y = *b.ball;
    if (x.pos != y.pos || x.vel != y.vel || x.z != y.z || x.seen != y.seen || x.age != y.age)
      return differ(n, "ball");
  }
  if (a.robots.size() != b.robots.size()) return differ(n, "robot count");
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const auto &x = a.robots[i], &y = b.robots[i];
    if (x.team != y.team || x.id != y.id || x.pos != y.pos || x.heading != y.heading ||
        x.vel != y.vel || x.omega != y.omega || x.seen != y.seen || x.age != y.age) {
      return differ(n, "robot " + std::to_string(i));
    }
  }
  if (!(a.referee == b.referee)) return differ(n, "referee");
  if (!(a.field == b.field)) return differ(n, "field");
  return ::testing::AssertionSuccess();
}

replay::ReplayOptions default_options() {
  auto o = replay::options_from_config("");
  EXPECT_TRUE(o.ok());
  return o.ok() ? *o : replay::ReplayOptions{};
}

}  // namespace skillscope::testing
