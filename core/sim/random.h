// Deterministic random numbers for the simulator: std::mt19937_64 with our own mapping
// from raw bits to doubles (the standard distributions differ between libraries).
#pragma once

#include <cstdint>
#include <random>

namespace skillscope::sim {

// splitmix64 finaliser: mixes a seed with stream identifiers into one 64-bit seed.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0,
                       std::uint64_t c = 0);

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Generator for (seed, episode, stream), e.g. stream = robot or camera id.
  static Random stream(std::uint64_t seed, std::uint64_t episode, std::uint64_t id) {
    return Random(mix_seed(seed, episode, id));
  }

  std::uint64_t bits() { return engine_(); }
  double uniform();  // [0, 1), 53 random bits
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double gaussian();  // standard normal, Box-Muller
  double gaussian(double sigma) { return sigma * gaussian(); }
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace skillscope::sim
