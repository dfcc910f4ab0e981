// Deterministic random draws: std::mt19937_64 seeded from (config seed, frame index,
// robot), with raw bits mapped to doubles here (the std:: distributions are not portable).
#pragma once

#include <cstdint>
#include <random>

#include "core/world/world_frame.h"

namespace skillscope::skills {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Seeded from the configuration seed, the frame index and the robot (team and id).
  static Rng for_robot(std::uint64_t config_seed, std::uint64_t frame_index, world::TeamColor team,
                       std::uint32_t robot_id);

  std::uint64_t bits() { return engine_(); }
  // Uniform in [0, 1): the top 53 bits as the mantissa.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; the bias is below 2^-32
  // for the small n used here).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((engine_() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
  }

 private:
  std::mt19937_64 engine_;
};

// The seed for_robot uses: splitmix64 finalisers over the three inputs.
std::uint64_t robot_seed(std::uint64_t config_seed, std::uint64_t frame_index,
                         world::TeamColor team, std::uint32_t robot_id);

}  // namespace skillscope::skills
