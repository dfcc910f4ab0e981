// Collisions between opponents fast enough to be a foul (BOT_CRASH_UNIQUE in the rules: the
// robots' closing speed, centre to centre, above 1.5 m/s; the faster one's team is at
// fault). Seen on the true robot states, once per pair within a cooldown.
#pragma once

#include <Eigen/Core>
#include <map>
#include <utility>
#include <vector>

#include "core/common/robot_id.h"
#include "core/world/world_frame.h"

namespace skillscope::sim {

struct Crash {
  RobotId violator, victim;
  Eigen::Vector2d where = Eigen::Vector2d::Zero();  // between the two centres, m
  double speed = 0;                                 // closing speed, m/s
};

class CrashWatch {
 public:
  // `robot_radius`: m; two robots whose centres are within twice it (plus a margin for the
  // step) touch. `speed`: m/s of closing speed that makes a crash; `cooldown`: s.
  CrashWatch(double robot_radius, double speed, double cooldown)
      : touch_(2 * robot_radius + 0.02), speed_(speed), cooldown_(cooldown) {}

  std::vector<Crash> update(double t, const world::WorldFrame& f);

 private:
  double touch_, speed_, cooldown_;
  std::map<std::pair<RobotId, RobotId>, double> last_;  // the pair's last crash, s
};

}  // namespace skillscope::sim
