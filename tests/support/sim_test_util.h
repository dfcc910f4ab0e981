// Small helpers shared by the simulator tests.
#pragma once

#include <cmath>

#include "core/common/angles.h"
#include "core/sim/sim_world.h"

namespace skillscope::testing {

inline constexpr RobotId kBlue0{world::TeamColor::kBlue, 0};
inline constexpr RobotId kYellow0{world::TeamColor::kYellow, 0};

// Runs the world for `seconds` of simulated time.
inline void run_for(sim::SimWorld& w, double seconds) {
  const auto n = static_cast<long>(std::lround(seconds / w.params().physics_dt));
  for (long i = 0; i < n; ++i) w.step();
}

// Centre-to-ball distance when the ball touches the face.
inline double contact(const sim::SimParams& p) { return p.robot.face_distance + p.ball.radius; }

}  // namespace skillscope::testing
