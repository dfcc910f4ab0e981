// A long synthetic match log (vision from several cameras, referee at 10 Hz), streamed to
// a LogWriter so that an hour-long log never sits in memory. For benchmarks and demos;
// robots move on smooth paths and the ball is held on a dribbler, then passed at 2.5-4.5
// m/s to another robot, over and over: not soccer, but every analyzer has work to do.
#pragma once

#include <cstdint>
#include <string>

#include "core/common/result.h"
#include "core/log/log_writer.h"

namespace skillscope::testing {

struct SyntheticMatchOptions {
  double duration_s = 3600;
  int cameras = 4;  // quadrants of a 12 x 9 m field, overlapping by 0.3 m
  double camera_rate_hz = 75;
  int robots_per_team = 6;
  double referee_rate_hz = 10;
  double noise_m = 0.003;
  std::uint64_t seed = 1;
  std::int64_t start_ns = 1'700'000'000'000'000'000;
  std::string yellow_name = "Synthetic Yellow", blue_name = "Synthetic Blue";  // the referee's
};

struct SyntheticMatchStats {
  std::uint64_t vision_records = 0, referee_records = 0;
};

Result<SyntheticMatchStats> write_synthetic_match(log::LogWriter& writer,
                                                  const SyntheticMatchOptions& options);

// A gzip log at `path` of `seconds` of synthetic match (level 1), written and closed.
Status write_synthetic_match_file(const std::string& path, double seconds, std::uint64_t seed);
// The same with the options given (duration and seed among them).
Status write_synthetic_match_file(const std::string& path, const SyntheticMatchOptions& options);

}  // namespace skillscope::testing
