#include "tests/support/world_test_util.h"

#include <gtest/gtest.h>

namespace skillscope::testing {

void add_vision(testing::LogBuilder& b, const testing::SyntheticScene& scene,
                const testing::VisionSimOptions& options) {
  testing::generate_vision(scene, options, [&](std::int64_t ns, const SSL_WrapperPacket& p) {
    b.record(ns, log::MessageType::kVision2014, p);
  });
}

RunResult run_world(const std::string& path, world::WorldOptions options) {
  RunResult out;
  options.on_problem = [&out](const Error& e) { out.problems.push_back(e); };
  auto stream = world::WorldStream::open(path, options);
  EXPECT_TRUE(stream.ok()) << (stream.ok() ? "" : stream.error().to_string());
  if (!stream.ok()) return out;
  stream->for_each([&](const world::WorldFrame& f) { out.frames.push_back(f); });
  out.stats = stream->stats();
  return out;
}

}  // namespace skillscope::testing
