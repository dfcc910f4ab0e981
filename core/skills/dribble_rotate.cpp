// D_R (section 3.3, eq. (3)-(5)).
#include <cmath>

#include "core/common/angles.h"
#include "core/skills/skills.h"

namespace skillscope::skills {
namespace {
constexpr double kArcStep = kPi / 12;  // one waypoint per 15 deg of arc

SkillCommand circle_forward(const world::WorldFrame& frame, const world::RobotState& rho,
                            const Vec2& target, const SkillsConfig& cfg) {
  SkillCommand c;
  c.dribbler = true;
  const Vec2 ball = frame.ball->pos;
  const Vec2 to_ball = unit_or(ball - rho.pos, unit_vector(rho.heading));
  // section 3.3 read literally: "the robot drives forward with speed s while gradually
  // changing its orientation with speed omega, forming a circle of radius R, the
  // constraint s = omega R holds". It carries the ball forward round the circle (R = s /
  // omega), facing inward of its motion by phi of eq. (5): the circling moves the ball away
  // from a taker behind it (the paper's account of D_R against clear-ball in EXP2).
  const double final_heading = angle_of(unit_or(target - ball, to_ball));
  const double error = wrap_angle(final_heading - rho.heading);
  c.target_location = ball - unit_vector(final_heading) * cfg.dribble_radius();
  if (std::abs(error) <= cfg.rotate_done) {
    c.target_angle = final_heading;
    c.path = {c.target_location};
    return c;
  }
  const double dir = error > 0 ? 1.0 : -1.0;
  const double R = cfg.rotate_speed / cfg.rotate_omega;
  // Slow down into the final heading so that K finds the robot facing pt and no longer
  // carrying the ball sideways (a kick keeps the robot's sideways velocity): the turn rate
  // that stops in the remaining angle at the dribbling deceleration, a_max / R.
  const double omega =
      std::min(cfg.rotate_omega, std::sqrt(2 * cfg.dribble_limits.a_max / R * std::abs(error)));
  const double s = omega * R;
  const double phi = dribble_heading_offset(omega, R, cfg.mu, cfg.g);  // eq. (5)
  // The heading leads the direction of motion by phi toward the circle's centre.
  const double motion = rho.heading - dir * phi;
  c.target_angle = wrap_angle(rho.heading + dir * std::min(std::abs(error), kArcStep));
  c.velocity = unit_vector(motion) * s;
  c.angular_velocity = dir * omega;
  // Waypoints round the circle (centre to the turning side of the motion) until facing pt.
  const Vec2 centre = rho.pos + unit_vector(motion + dir * kPi / 2) * R;
  const int steps = static_cast<int>(std::ceil(std::abs(error) / kArcStep));
  const double from = angle_of(rho.pos - centre);
  for (int i = 1; i <= steps; ++i) {
    c.path.push_back(centre + unit_vector(from + error * i / steps) * R);
  }
  return c;
}
}  // namespace

SkillCommand dribble_rotate(const world::WorldFrame& frame, const world::RobotState& rho,
                            const Vec2& target, const SkillsConfig& cfg) {
  SkillCommand c;
  c.dribbler = true;
  if (!frame.ball) {
    c.target_location = rho.pos;
    c.target_angle = rho.heading;
    return c;
  }
  const Vec2 ball = frame.ball->pos;
  const Vec2 to_ball = unit_or(ball - rho.pos, unit_vector(rho.heading));
  if (ball_contact(rho, ball, cfg).lost()) {
    // Approach the closest location facing the ball.
    c.target_location = ball - to_ball * cfg.robot_radius;
    c.target_angle = angle_of(to_ball);
    c.path = {c.target_location};
    return c;
  }
  if (cfg.rotate_speed > 0) return circle_forward(frame, rho, target, cfg);
  const double R = cfg.dribble_radius();
  const double final_heading = angle_of(unit_or(target - ball, to_ball));
  const double bearing = angle_of(to_ball);
  const double error = wrap_angle(final_heading - bearing);
  c.target_location = ball - unit_vector(final_heading) * R;
  if (std::abs(error) <= cfg.rotate_done) {
    c.target_angle = final_heading;
    c.path = {c.target_location};
    return c;
  }
  const double dir = error > 0 ? 1.0 : -1.0;
  const double omega = cfg.rotate_omega;
  const double phi = dribble_heading_offset(omega, R, cfg.mu, cfg.g);  // eq. (5)
  c.target_angle = wrap_angle(bearing + dir * phi);
  // The centre circles the ball at radius R: tangential speed s = omega R.
  const Vec2 radial = -to_ball;  // ball to robot
  const Vec2 tangent(-radial.y() * dir, radial.x() * dir);
  c.velocity = tangent * (omega * R);
  c.angular_velocity = dir * omega;
  const int steps = static_cast<int>(std::ceil(std::abs(error) / kArcStep));
  const double from = angle_of(radial);
  for (int i = 1; i <= steps; ++i) {
    c.path.push_back(ball + unit_vector(from + error * i / steps) * R);
  }
  return c;
}

}  // namespace skillscope::skills
