#include "core/skills/rng.h"

#include "core/common/splitmix.h"

namespace skillscope::skills {

std::uint64_t robot_seed(std::uint64_t config_seed, std::uint64_t frame_index,
                         world::TeamColor team, std::uint32_t robot_id) {
  const std::uint64_t robot = RobotId{team, robot_id}.packed();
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
