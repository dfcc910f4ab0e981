#include "core/sim/ball_approach.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"
#include "core/sim/ball_dynamics.h"
#include "core/sim/motion_controller.h"

namespace skillscope::sim {
namespace {
double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }
Eigen::Vector2d unit(double a) { return {std::cos(a), std::sin(a)}; }
}  // namespace

double lane_clearance(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                      std::span<const Eigen::Vector2d> obstacles, double half_width) {
  const Eigen::Vector2d lane = to - from;
  const double length = lane.norm();
  if (length <= 0) return kPi;
  const double lane_angle = angle_of(lane);
  double clearance = kPi;
  for (const Eigen::Vector2d& o : obstacles) {
    const Eigen::Vector2d rel = o - from;
    const double d = rel.norm();
    if (d >= length || rel.dot(lane) <= 0) continue;  // beyond the target or behind
    const double half = d <= half_width ? kPi / 2 : std::asin(half_width / d);
    clearance = std::min(clearance, std::abs(wrap_angle(angle_of(rel) - lane_angle)) - half);
  }
  return clearance;
}

Eigen::Vector2d detour(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                       std::span<const Eigen::Vector2d> obstacles, double clearance,
                       double margin) {
  const Eigen::Vector2d seg = to - from;
  const double len2 = seg.squaredNorm();
  if (len2 <= 1e-12) return to;
  double first = 2.0;
  Eigen::Vector2d out = to;
  for (const Eigen::Vector2d& o : obstacles) {
    const double t = std::clamp((o - from).dot(seg) / len2, 0.0, 1.0);
    const Eigen::Vector2d closest = from + t * seg;
    const double d = (o - closest).norm();
    if (d >= clearance || t >= first || (o - to).norm() < clearance) continue;
    first = t;
    // Pass beside the obstacle: offset perpendicular to the segment, away from it.
    Eigen::Vector2d side(-seg.y(), seg.x());
    side.normalize();
    if ((closest - o).dot(side) < 0) side = -side;
    out = o + side * (clearance + margin);
  }
  return out;
}

Pose approach_ball(const Eigen::Vector2d& robot, double heading, const Eigen::Vector2d& robot_vel,
                   const Eigen::Vector2d& ball, const Eigen::Vector2d& dir, const SimParams& sim,
                   const ApproachParams& p) {
  const double face = contact_distance(sim.robot, sim.ball);
  const double target_heading = angle_of(dir);
  const Eigen::Vector2d rel = robot - ball;
  // Angle of the robot around the ball, measured from the side opposite to dir.
  const double off = wrap_angle(angle_of(rel) - angle_of(-dir));
  Pose pose;
  pose.heading = target_heading;
  const bool facing = std::abs(wrap_angle(heading - target_heading)) < p.aligned;
  if (std::abs(off) < p.aligned && facing) {
    pose.pos = ball - dir * (face - p.push_depth);  // drive in: the face reaches the ball
    pose.aligned = true;
    const double lateral = std::abs(dir.x() * rel.y() - dir.y() * rel.x());
    pose.kick_ready = std::abs(wrap_angle(heading - target_heading)) < p.kick_heading &&
                      lateral < p.kick_lateral &&
                      std::abs(dir.x() * robot_vel.y() - dir.y() * robot_vel.x()) < p.kick_drift;
    return pose;
  }
  const double lined_up = face + p.standoff;
  if (std::abs(off) < 2 * p.aligned || rel.norm() > p.circle_radius + 0.2) {
    // Roughly behind already, or far away: head for the standoff point.
    const Eigen::Vector2d behind = ball - dir * lined_up;
    // Far away and on the wrong side: aim at the circle around the ball first.
    if (std::abs(off) > kPi / 2 && rel.norm() > p.circle_radius + 0.2) {
      const double step = std::copysign(std::min(std::abs(off), p.max_step), off);
      pose.pos = ball + unit(angle_of(-dir) + off - step) * p.circle_radius;
    } else {
      pose.pos = behind;
    }
    return pose;
  }
  // Close and on the wrong side: go around the ball on a circle, a step at a time.
  const double step = std::copysign(std::min(std::abs(off), p.max_step), off);
  const double radius = std::max(p.circle_radius, lined_up);
  pose.pos = ball + unit(angle_of(-dir) + off - step) * radius;
  return pose;
}

}  // namespace skillscope::sim
