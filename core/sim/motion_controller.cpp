#include "core/sim/motion_controller.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"
#include "core/motion/trajectory.h"

namespace skillscope::sim {
namespace {

Eigen::Vector2d limit_norm(const Eigen::Vector2d& v, double max) {
  const double n = v.norm();
  return n > max && n > 0 ? Eigen::Vector2d(v * (max / n)) : v;
}
}  // namespace

VelocityCommand next_velocity(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel,
                              double heading, double omega, const Eigen::Vector2d& target,
                              double target_heading, const MotionLimits& limits, double dt) {
  VelocityCommand cmd;
  const motion::Trajectory2D traj =
      motion::plan_2d(pos, vel, target, motion::Limits{limits.v_max, limits.a_max});
  Eigen::Vector2d v = traj.duration() > dt ? traj.velocity(dt) : Eigen::Vector2d::Zero();
  v = vel + limit_norm(v - vel, limits.a_max * dt);
  cmd.vel = limit_norm(v, std::max(limits.v_max, vel.norm() - limits.a_max * dt));

  const double goal = heading + wrap_angle(target_heading - heading);
  const motion::Profile1D turn =
      motion::plan_1d(heading, omega, goal, limits.omega_max, limits.alpha_max);
  double w = turn.duration() > dt ? turn.velocity(dt) : 0.0;
  w = omega + std::clamp(w - omega, -limits.alpha_max * dt, limits.alpha_max * dt);
  const double w_cap = std::max(limits.omega_max, std::abs(omega) - limits.alpha_max * dt);
  cmd.omega = std::clamp(w, -w_cap, w_cap);
  return cmd;
}

Eigen::Vector2d track_velocity(const Eigen::Vector2d& vel, const Eigen::Vector2d& target,
                               const MotionLimits& limits, double dt) {
  const Eigen::Vector2d goal = limit_norm(target, limits.v_max);
  return vel + limit_norm(goal - vel, limits.a_max * dt);
}

double track_omega(double omega, double target, const MotionLimits& limits, double dt) {
  const double goal = std::clamp(target, -limits.omega_max, limits.omega_max);
  return omega + std::clamp(goal - omega, -limits.alpha_max * dt, limits.alpha_max * dt);
}

}  // namespace skillscope::sim
