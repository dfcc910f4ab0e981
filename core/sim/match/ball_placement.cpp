#include "core/sim/match/ball_placement.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"

namespace skillscope::sim {
namespace {

constexpr double kHoldAngle = 0.45;  // rad either side of the heading: the ball on the dribbler
constexpr double kHoldSlack = 0.06;  // m beyond the dribbler the ball still counts as held
constexpr double kStage = 0.2;       // m from the ball where the robot slows down to take it

double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

}  // namespace

RobotCommand place_ball(const world::RobotState& r, const Eigen::Vector2d& ball,
                        const Eigen::Vector2d& spot, const PlacementMotion& m) {
  RobotCommand c;
  c.label = "place";
  const Eigen::Vector2d rel = ball - r.pos;
  const Eigen::Vector2d to_ball = rel.norm() > 1e-6
                                      ? Eigen::Vector2d(rel.normalized())
                                      : Eigen::Vector2d(std::cos(r.heading), std::sin(r.heading));
  if ((spot - ball).norm() <= m.release_distance) {
    // Placed: let go and back off along the robot's own line from the ball, facing it.
    c.target_pos = ball - to_ball * (m.hold_offset + m.back_off);
    c.target_heading = angle_of(to_ball);
    c.dribbler = false;
    c.max_speed = 0.5;
    return c;
  }
  c.dribbler = true;
  const bool held = rel.norm() <= m.hold_offset + kHoldSlack &&
                    std::abs(wrap_angle(angle_of(rel) - r.heading)) <= kHoldAngle;
  if (held) {
    // Carry it along the robot's own axis: pushed ahead when the spot lies in front, pulled
    // back (off a wall) when it lies behind, never dragged sideways off the dribbler. The
    // centre goes to where the ball on the dribbler lies on the spot.
    const Eigen::Vector2d h(std::cos(r.heading), std::sin(r.heading));
    const Eigen::Vector2d d = spot - ball;
    const Eigen::Vector2d axis =
        d.norm() < 1e-6 ? h : Eigen::Vector2d(d.dot(h) >= 0 ? d.normalized() : -d.normalized());
    c.target_pos = spot - axis * m.hold_offset;
    c.target_heading = angle_of(axis);
    // The bar pulls the ball back gently (sim.dribbler.bar_accel): slow down near the spot
    // so that it does not roll on off the dribbler when the robot stops.
    c.max_speed = std::clamp(d.norm(), 0.1, m.carry_speed);
    c.max_omega = 2.0;
    return c;
  }
  // Fetch it from the side the robot is on, facing it, slowly for the last stretch.
  c.target_pos = ball - to_ball * m.hold_offset;
  c.target_heading = angle_of(to_ball);
  if (rel.norm() < m.hold_offset + kStage) c.max_speed = m.carry_speed;
  return c;
}

Eigen::Vector2d clear_of_placement(const Eigen::Vector2d& target, const Eigen::Vector2d& ball,
                                   const Eigen::Vector2d& spot, double clearance) {
  const Eigen::Vector2d seg = spot - ball;
  const double len2 = seg.squaredNorm();
  const double s = len2 > 1e-12 ? std::clamp((target - ball).dot(seg) / len2, 0.0, 1.0) : 0.0;
  const Eigen::Vector2d nearest = ball + s * seg;
  const Eigen::Vector2d off = target - nearest;
  if (off.norm() >= clearance) return target;
  Eigen::Vector2d dir;
  if (off.norm() > 1e-6) {
    dir = off.normalized();
  } else if (len2 > 1e-12) {
    dir = Eigen::Vector2d(-seg.y(), seg.x()).normalized();  // on the line: step to its side
  } else {
    dir = Eigen::Vector2d(1, 0);
  }
  return nearest + dir * clearance;
}

}  // namespace skillscope::sim
