// Helpers of the replay tests: the sample log, a linear pass over it, frame equality.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "analyzers/replay/replay_options.h"
#include "core/world/world_frame.h"

namespace skillscope::testing {

inline std::string sample_log() {
  return std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";
}

// Every frame of `path` as the CLI's `frames` reads it, and the first record's time.
std::vector<world::WorldFrame> linear_pass(const std::string& path, Timestamp* origin = nullptr);

// Field-by-field equality with the first difference named.
::testing::AssertionResult same_frame(const world::WorldFrame& a, const world::WorldFrame& b);

replay::ReplayOptions default_options();

}  // namespace skillscope::testing
