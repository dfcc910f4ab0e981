#include "core/skills/alignment.h"

#include <cmath>

namespace skillscope::skills {

double estimated_heading(const world::RobotState& rho, const Vec2& ball) {
  constexpr double kMovingSpeed = 0.2;  // m/s
  if (rho.vel.norm() > kMovingSpeed) return std::atan2(rho.vel.y(), rho.vel.x());
  const Vec2 to_ball = ball - rho.pos;
  return to_ball.norm() > 1e-9 ? std::atan2(to_ball.y(), to_ball.x()) : 0.0;
}

Alignment alignment(const world::RobotState& rho, const Vec2& ball, const Vec2& target,
                    const SkillsConfig& cfg) {
  Alignment a;
  a.heading_estimated = !rho.heading_known;
  const Vec2 phi = unit_vector(rho.heading_known ? rho.heading : estimated_heading(rho, ball));
  const Vec2 to_target = target - rho.pos;
  const double n = to_target.norm();
  a.cosine = n > 1e-12 ? phi.dot(to_target) / n : 1.0;
  a.distance = (ball - rho.pos).norm();
  a.aligned = a.cosine > cfg.align_cos && a.distance < cfg.align_distance;
  return a;
}

bool possession_threat(double d_rho, double d_t, double m_enter, double m_exit) {
  return d_rho + d_rho * m_enter > d_t || d_t < m_exit;
}

PossessionThreat possession_threat(const world::WorldFrame& frame, const world::RobotState& rho,
                                   const Vec2& ball, const SkillsConfig& cfg) {
  PossessionThreat p;
  p.d_rho = (ball - rho.pos).norm();
  const world::TeamColor them = world::opponent(rho.team);
  for (const auto& r : frame.robots) {
    if (r.team != them) continue;
    const double d = (ball - r.pos).norm();
    if (!p.d_t || d < *p.d_t) {
      p.d_t = d;
      p.opponent = r.id;
    }
  }
  p.threat = p.d_t && possession_threat(p.d_rho, *p.d_t, cfg.m_enter, cfg.m_exit);
  return p;
}

}  // namespace skillscope::skills
