#include "core/skills/skill.h"

#include <cmath>

#include "core/skills/pass_evaluation.h"
#include "core/skills/skills.h"

namespace skillscope::skills {

const char* skill_name(Skill s) {
  switch (s) {
    case Skill::kKick: return "K";
    case Skill::kAlignNonDribbling: return "A_ND";
    case Skill::kDribbleRotate: return "D_R";
    case Skill::kDribbleMove: return "D_M";
  }
  return "?";
}

BallContact ball_contact(const world::RobotState& rho, const Vec2& ball, const SkillsConfig& cfg) {
  const Vec2 rb = to_robot_frame(rho.pos, rho.heading, ball);
  BallContact c;
  c.front = rb.x() > 0;
  c.close = rb.x() < cfg.robot_radius + 2 * cfg.ball_radius;
  c.on_dribbler = std::abs(rb.y()) <= cfg.dribbler_width / 2;
  return c;
}

double dribble_heading_offset(double omega, double radius, double mu, double g) {
  return std::atan(omega * omega * radius / (mu * g));  // eq. (5)
}

SkillCommand kick(const world::WorldFrame& frame, const world::RobotState& rho, const Vec2& target,
                  const SkillsConfig& cfg) {
  SkillCommand c;
  if (!frame.ball) {
    c.target_location = rho.pos;
    c.target_angle = rho.heading;
    return c;
  }
  const Vec2 ball = frame.ball->pos;
  const Vec2 dir = unit_or(target - ball, unit_vector(rho.heading));
  c.target_location = ball - dir * cfg.dribble_radius();
  c.target_angle = angle_of(dir);
  c.dribbler = true;
  const int side = attacked_goal_side(frame, rho.team);
  c.kick_speed = in_goal_mouth(frame.field, side, target)
                     ? cfg.max_kick_speed
                     : cfg.ball_model.kick_speed_for((target - ball).norm(), cfg.receive_speed,
                                                     cfg.max_kick_speed);
  c.path = {c.target_location};
  return c;
}

SkillCommand run_skill(Skill skill, const world::WorldFrame& frame, const world::RobotState& rho,
                       const Vec2& target, const SkillsConfig& cfg, SkillState& state, Rng& rng) {
  switch (skill) {
    case Skill::kKick: return kick(frame, rho, target, cfg);
    case Skill::kAlignNonDribbling: return align_non_dribbling(frame, rho, target, cfg);
    case Skill::kDribbleRotate: return dribble_rotate(frame, rho, target, cfg);
    case Skill::kDribbleMove: return dribble_move(frame, rho, target, cfg, state, rng);
  }
  return kick(frame, rho, target, cfg);
}

}  // namespace skillscope::skills
