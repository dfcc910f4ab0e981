#include "core/skills/rng.h"

namespace skillscope::skills {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t robot_seed(std::uint64_t config_seed, std::uint64_t frame_index,
                         world::TeamColor team, std::uint32_t robot_id) {
  const std::uint64_t robot = (static_cast<std::uint64_t>(team) << 32) | robot_id;
  std::uint64_t h = splitmix64(config_seed);
  h = splitmix64(h ^ frame_index);
  h = splitmix64(h ^ robot);
  return h;
}

Rng Rng::for_robot(std::uint64_t config_seed, std::uint64_t frame_index, world::TeamColor team,
                   std::uint32_t robot_id) {
  return Rng(robot_seed(config_seed, frame_index, team, robot_id));
}

}  // namespace skillscope::skills
