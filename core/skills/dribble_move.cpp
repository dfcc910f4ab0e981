// D_M, Algorithm 2 (section 3.4).
#include <cmath>

#include "core/common/angles.h"
#include "core/skills/rrt.h"
#include "core/skills/skills.h"

namespace skillscope::skills {

bool turning_threat(const world::WorldFrame& frame, const world::RobotState& rho, int direction,
                    const SkillsConfig& cfg) {
  const world::TeamColor them = world::opponent(rho.team);
  for (const auto& r : frame.robots) {
    if (r.team != them) continue;
    const Vec2 off = r.pos - rho.pos;
    if (off.norm() > cfg.turning_threat_distance) continue;
    const double bearing = wrap_angle(angle_of(off) - rho.heading);
    // On the side the ball sweeps toward: left for a CCW turn, right for a CW turn.
    if (direction * bearing > 0 && direction * bearing < kPi) return true;
  }
  return false;
}

SkillCommand dribble_move(const world::WorldFrame& frame, const world::RobotState& rho,
                          const Vec2& target, const SkillsConfig& cfg, SkillState& state,
                          Rng& rng) {
  SkillCommand c;
  c.dribbler = true;
  c.target_location = rho.pos;
  c.target_angle = rho.heading;
  if (!frame.ball) return c;
  const Vec2 ball = frame.ball->pos;
  if (ball_contact(rho, ball, cfg).lost()) {
    // Regain the ball: an ERRT path to the contact point on the robot's side of it.
    const Vec2 contact =
        ball + unit_or(rho.pos - ball, -unit_vector(rho.heading)) * cfg.dribble_radius();
    const RrtProblem pr = make_rrt_problem(frame, rho, contact, cfg);
    c.path = plan_rrt(pr, cfg, state.waypoint_cache, rng).path;
    if (!c.path.empty()) c.target_location = c.path.front();
    c.target_angle = angle_of(unit_or(ball - rho.pos, unit_vector(rho.heading)));
    state.turn_direction = 0;
    return c;
  }
  const RrtProblem pr = make_rrt_problem(frame, rho, target, cfg);
  c.path = plan_rrt(pr, cfg, state.waypoint_cache, rng).path;
  if (c.path.empty()) {  // already there, nowhere to go
    state.turn_direction = 0;
    return c;
  }
  const Vec2 p1 = c.path.front();
  const double dist = (p1 - rho.pos).norm();
  const double p1_angle = dist > 1e-9 ? angle_of(p1 - rho.pos) : rho.heading;
  const double error = wrap_angle(p1_angle - rho.heading);
  // An in-place turn under way goes on until the heading reaches P1_angle ("rotates in
  // place", then moves): ending it as soon as the error dips under alpha let a P1 that
  // moves with each new ERRT path end and restart the turn, reversing it mid-way while
  // the opponent closed in.
  const bool turning = state.turn_direction != 0 && state.turn_direction * error > cfg.rotate_done;
  if (turning || std::abs(error) > cfg.alpha || dist < cfg.d_min) {
    // Stop and rotate in place with the ball toward P1; the long way round when an
    // opponent is close on the side of the short way (and not on the other side).
    int dir = state.turn_direction;
    if (dir == 0) {
      dir = error >= 0 ? 1 : -1;
      if (turning_threat(frame, rho, dir, cfg) && !turning_threat(frame, rho, -dir, cfg))
        dir = -dir;
      state.turn_direction = dir;
    }
    c.target_location = rho.pos;
    c.target_angle = p1_angle;
    if (std::abs(error) > 1e-9) c.angular_velocity = dir * cfg.turn_in_place_omega;
    c.velocity = Vec2::Zero();
    return c;
  }
  state.turn_direction = 0;
  // Step to P1 turning by gamma of the heading error. The paper prints
  // R_angle + (R_angle - P1_angle) * gamma, which turns away from P1; the text says D_M
  // turns toward the next point, so the sign is (P1_angle - R_angle).
  c.target_location = p1;
  c.target_angle = wrap_angle(rho.heading + error * cfg.gamma);
  // Toward P1 within the dribbling limits, slow enough to stop there: the bang-bang
  // braking curve v = sqrt(2 a d), capped at the dribbling speed.
  const double speed =
      std::min(cfg.dribble_limits.v_max, std::sqrt(2 * cfg.dribble_limits.a_max * dist));
  c.velocity = (p1 - rho.pos) / dist * speed;
  return c;
}

}  // namespace skillscope::skills
