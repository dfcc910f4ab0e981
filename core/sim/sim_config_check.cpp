// Range checks of the simulator's config (validate_sim_config in sim_config_io.h): the
// static bounds are declared in proto/skillscope_sim.proto, the cross-field ones here.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/common/declared_ranges.h"
#include "core/common/range_check.h"
#include "core/sim/sim_config_io.h"

namespace skillscope::sim {

Status validate_sim_config(const config::SimConfig& c, const std::string& source) {
  if (Status st = check_declared_ranges(c, "sim.", source); !st) return st;
  // The bounds that depend on another field; the static ones are declared in the proto.
  const auto& ph = c.physics();
  const auto& r = c.robot();
  const auto& k = c.kicker();
  const auto& tm = c.teammate();
  return check_ranges(
      {
          {"sim.robot.face_distance", r.face_distance(), 0, r.radius(), true},
          {"sim.robot.dribbling_v_max", r.dribbling_v_max(), 0, r.v_max(), true},
          {"sim.robot.dribbling_omega_max", r.dribbling_omega_max(), 0, r.omega_max(), true},
          {"sim.robot.dribbling_alpha_max", r.dribbling_alpha_max(), 0, r.alpha_max(), true},
          {"sim.dribbler.width", c.dribbler().width(), 0, 2 * r.radius(), true},
          {"sim.kicker.width", k.width(), 0, 2 * r.radius(), true},
          {"sim.experiment.control_dt", c.experiment().control_dt(), ph.dt(), 1},
          {"sim.experiment.pass_arrival_speed", c.experiment().pass_arrival_speed(), 0,
           k.max_speed()},
          {"sim.teammate.area_max_x", tm.area_max_x(), tm.area_min_x(), 20},
          {"sim.teammate.area_max_y", tm.area_max_y(), tm.area_min_y(), 20},
          {"sim.kick_policy.arrival_speed", c.kick_policy().arrival_speed(), 0, k.max_speed()},
          {"sim.match.control_dt", c.match().control_dt(), ph.dt(), 1},
      },
      source);
}

}  // namespace skillscope::sim
