// Helpers for the world-model tests: write synthetic logs, run WorldStream, compare.
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/world/world_stream.h"
#include "tests/support/log_builder.h"
#include "tests/support/synthetic_vision.h"

namespace skillscope::testing {

// Appends the generated vision packets of `scene` to `b` as type 4 records.
void add_vision(testing::LogBuilder& b, const testing::SyntheticScene& scene,
                const testing::VisionSimOptions& options);

struct RunResult {
  std::vector<world::WorldFrame> frames;
  std::vector<Error> problems;
  world::WorldStats stats;
};
// Streams the log at `path` through WorldStream and keeps every frame.
RunResult run_world(const std::string& path, world::WorldOptions options = {});

}  // namespace skillscope::testing
