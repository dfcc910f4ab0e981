#include "core/skills/alignment.h"

namespace skillscope::skills {

Alignment alignment(const world::RobotState& rho, const Vec2& ball, const Vec2& target,
                    const SkillsConfig& cfg) {
  Alignment a;
  const Vec2 phi = unit_vector(rho.heading);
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
