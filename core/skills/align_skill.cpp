// A-not-D (section 3.2, Fig. 4).
#include <cmath>

#include "core/common/angles.h"
#include "core/skills/skills.h"

namespace skillscope::skills {
namespace {
constexpr double kArcStep = kPi / 6;  // one waypoint per 30 deg of arc
}

SkillCommand align_non_dribbling(const world::WorldFrame& frame, const world::RobotState& rho,
                                 const Vec2& target, const SkillsConfig& cfg) {
  SkillCommand c;
  c.dribbler = false;
  if (!frame.ball) {
    c.target_location = rho.pos;
    c.target_angle = rho.heading;
    return c;
  }
  const Vec2 ball = frame.ball->pos;
  const Vec2 back = unit_or(ball - target, -unit_vector(rho.heading));
  c.target_location = ball + back * cfg.robot_radius;
  c.target_angle = angle_of(-back);
  // Around the ball on a circle that clears it, when the straight way passes through it.
  const double clear = cfg.robot_radius + cfg.ball_radius;
  if (segment_distance(rho.pos, c.target_location, ball) < clear) {
    const double radius = std::max((rho.pos - ball).norm(), clear + cfg.ball_radius);
    const double from = angle_of(rho.pos - ball), to = angle_of(back);
    const double sweep = wrap_angle(to - from);
    const int steps = static_cast<int>(std::ceil(std::abs(sweep) / kArcStep));
    for (int i = 1; i < steps; ++i) {
      c.path.push_back(ball + unit_vector(from + sweep * i / steps) * radius);
    }
  }
  c.path.push_back(c.target_location);
  return c;
}

}  // namespace skillscope::skills
