// Robot motion control: re-plans a bang-bang trajectory to the target pose every step
// (core/motion) and commands the velocity it reaches one step later.
#pragma once

#include <Eigen/Core>

#include "core/common/angles.h"

namespace skillscope::sim {

// A robot's limits of the moment (SimWorld fills them from RobotParams).
struct MotionLimits {
  double v_max = 0;      // m/s
  double a_max = 0;      // m/s^2
  double omega_max = 0;  // rad/s
  double alpha_max = 0;  // rad/s^2
};

struct VelocityCommand {
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();
  double omega = 0;
};

using skillscope::wrap_angle;  // core/common/angles.h

// Velocity and angular velocity for the next `dt`: the planned trajectory's velocity at
// t = dt, with the change from the current velocity bounded by a_max * dt and alpha_max * dt
// (so a robot knocked off its plan by a contact still obeys the limits).
VelocityCommand next_velocity(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel,
                              double heading, double omega, const Eigen::Vector2d& target,
                              double target_heading, const MotionLimits& limits, double dt);

// For commands that prescribe a motion rather than a pose: moves the current velocity
// toward `target` (capped at v_max / omega_max) within the acceleration limits.
Eigen::Vector2d track_velocity(const Eigen::Vector2d& vel, const Eigen::Vector2d& target,
                               const MotionLimits& limits, double dt);
double track_omega(double omega, double target, const MotionLimits& limits, double dt);

}  // namespace skillscope::sim
