#include "core/sim/ball_dynamics.h"

#include <algorithm>
#include <cmath>

namespace skillscope::sim {
namespace {
Eigen::Vector2d rotate(const Eigen::Vector2d& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }
}  // namespace

double decelerate(double speed, double dt, BallPhase& phase, const BallParams& p) {
  const double as = std::abs(p.acc_slide), ar = std::abs(p.acc_roll);
  if (phase.sliding) {
    const double after = speed - as * dt;
    if (after > phase.v_switch) return after;
    // Switch inside the step: slide down to v_switch, roll for the rest of the step.
    const double t_slide = std::max(0.0, (speed - phase.v_switch) / as);
    phase.sliding = false;
    return std::max(0.0, std::min(speed, phase.v_switch) - ar * (dt - t_slide));
  }
  return std::max(0.0, speed - ar * dt);
}

Eigen::Vector2d to_robot_frame(const RobotKinematics& k, const Eigen::Vector2d& p) {
  return rotate(p - k.pos, -k.heading);
}

bool in_dribbler_zone(const RobotKinematics& k, const Eigen::Vector2d& ball, const SimParams& p) {
  const Eigen::Vector2d r = to_robot_frame(k, ball);
  const double xc = contact_distance(p.robot, p.ball);
  return r.x() >= xc - p.dribbler.zone_behind && r.x() <= xc + p.dribbler.zone_ahead &&
         std::abs(r.y()) <= p.dribbler.width / 2;
}

bool on_kicker(const RobotKinematics& k, const Eigen::Vector2d& ball, const SimParams& p) {
  const Eigen::Vector2d r = to_robot_frame(k, ball);
  const double xc = contact_distance(p.robot, p.ball);
  return r.x() >= xc - p.dribbler.zone_behind && r.x() <= xc + p.kicker.zone_ahead &&
         std::abs(r.y()) <= p.kicker.width / 2;
}

DribblerForce dribbler_force(const RobotKinematics& k, const Eigen::Vector2d& ball_pos,
                             const Eigen::Vector2d& ball_vel, const SimParams& p, double pressed) {
  const DribblerParams& d = p.dribbler;
  const double xc = contact_distance(p.robot, p.ball);
  const Eigen::Vector2d h(std::cos(k.heading), std::sin(k.heading));  // face normal
  const Eigen::Vector2d b = perp(h);                                  // along the bar
  const Eigen::Vector2d r = xc * h;                                   // centre -> contact point
  const Eigen::Vector2d pc = k.pos + r;
  const Eigen::Vector2d vc = k.vel + k.omega * perp(r);
  const Eigen::Vector2d ac = k.accel + k.alpha * perp(r) - k.omega * k.omega * r;

  // Carpet friction against the contact patch's slip; backspin moves the patch forward.
  const Eigen::Vector2d slip = ball_vel + d.backspin_speed * h;
  const Eigen::Vector2d drag = -d.mu * d.g * slip / std::max(slip.norm(), d.slip_epsilon);
  const Eigen::Vector2d pull = -d.bar_accel * h;

  // The face's normal force is Box2D's contact; what it must carry for the ball to move
  // with the contact point bounds the bar's sideways grip. No push is needed, or the
  // ball is off the face: no grip.
  const bool touching = to_robot_frame(k, ball_pos).x() <= xc + d.touch_tolerance;
  const double normal_needed = (ac - drag - pull).dot(h);
  const double normal = touching ? std::max(0.0, normal_needed) : 0.0;

  // Sideways, a spring-damper keeps the ball on the contact point within the grip.
  const double wn = d.spring_omega;
  const Eigen::Vector2d need =
      ac + wn * wn * (pc - ball_pos) + 2 * d.spring_zeta * wn * (vc - ball_vel);
  const double grip_needed = (need - drag).dot(b);
  const double grip_max = d.lateral_grip * std::max(normal, touching ? pressed : 0.0);
  const double grip = std::clamp(grip_needed, -grip_max, grip_max);
  const bool saturated = normal_needed < 0 || std::abs(grip_needed) > grip_max;
  return {drag + pull + grip * b, need, saturated};
}

Eigen::Vector2d kick_velocity(const RobotKinematics& k, double speed, const KickerParams& p) {
  const Eigen::Vector2d dir(std::cos(k.heading), std::sin(k.heading));
  const Eigen::Vector2d side = perp(dir);
  return dir * std::clamp(speed, 0.0, p.max_speed) + side * side.dot(k.vel);
}

}  // namespace skillscope::sim
