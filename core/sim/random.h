// Deterministic random numbers for the simulator: std::mt19937_64 with our own mapping
// from raw bits to doubles (the standard distributions differ between libraries).
#pragma once

#include <cstdint>
#include <random>

namespace skillscope::sim {

// splitmix64 finaliser: mixes a seed with stream identifiers into one 64-bit seed.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0,
                       std::uint64_t c = 0);

// Every random stream of the simulator, by name. A generator is drawn for (seed, key,
// stream): the key is what it serves (an experiment's episode, a rollout's index, a match
// team), and within one (seed, key) each id is one use. A stream that takes an offset (a
// camera, a robot, a rollout's actor slot) counts up from its id, and the next id leaves
// room for it. Where two domains share a key (a match's cameras are drawn for episode 0,
// and yellow's robots for team 0), their ids differ.
enum class Stream : std::uint64_t {
  kStartLayout = 0,  // an experiment episode's start perturbation (key: episode)
  kMatchRobot = 0,   // + robot id (< 100): a match robot's own draws (key: team)
  kRho = 1,          // the experiment's actors (key: episode)
  kRho2 = 2,
  kTaker = 3,
  kRolloutJitter = 5,   // a rollout's start perturbation (key: rollout index)
  kRolloutTakers = 7,   // which pressing opponents drive and which clear (key: index)
  kRolloutSkills = 11,  // a rollout's skills seed, the ERRT's (key: rollout index)
  kCamera = 100,        // + camera index: a camera's noise (key: episode; 0 in a match)
  kRolloutActor = 100,  // + slot: a rollout robot's actor (key: rollout index)
  kTeamPress = 300,     // a match team's pressing draws (key: team)
  kMatchStart = 999,    // a match's start jitter (key: 0)
  kMatchSkills = 1000,  // a match's skills seed, the ERRT's (key: 0)
};

// The seed of stream `s` (+ `offset`) for (seed, key): the project's mixer over them.
inline std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t key, Stream s,
                                 std::uint64_t offset = 0) {
  return mix_seed(seed, key, static_cast<std::uint64_t>(s) + offset);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Generator of stream `s` (+ `offset`, e.g. a camera or robot) for (seed, key).
  static Random stream(std::uint64_t seed, std::uint64_t key, Stream s, std::uint64_t offset = 0) {
    return Random(stream_seed(seed, key, s, offset));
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
