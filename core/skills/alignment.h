// Alignment A, eq. (1), and the possession threat P, eq. (2).
#pragma once

#include <cstdint>
#include <optional>

#include "core/skills/geometry.h"
#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"

namespace skillscope::skills {

struct Alignment {
  bool aligned = false;
  double cosine = 0;    // phi . (pt - p_rho) / (|phi| |pt - p_rho|), phi the heading
  double distance = 0;  // |p_b - p_rho|
  // The log gave no orientation for rho: phi is estimated_heading's, not a measurement.
  bool heading_estimated = false;
};

// The heading of a robot whose orientation the log does not give (heading_known false):
// the direction it moves in when faster than 0.2 m/s (a robot drives forward to the ball
// and with it), else the direction to the ball (a robot at the ball faces it).
double estimated_heading(const world::RobotState& rho, const Vec2& ball);

// eq. (1): aligned when the heading is within acos(a) of the target and the ball within d.
// The paper prints "< a"; its own reading ("aligned by less than acos(a)") needs cos > a.
// A robot of unknown heading is judged with estimated_heading.
Alignment alignment(const world::RobotState& rho, const Vec2& ball, const Vec2& target,
                    const SkillsConfig& cfg);

struct PossessionThreat {
  bool threat = false;
  double d_rho = 0;                       // |p_b - p_rho|
  std::optional<double> d_t;              // closest opponent's distance to the ball
  std::optional<std::uint32_t> opponent;  // its id
};

// eq. (2): P = d_rho + d_rho * M_enter > d_T  or  d_T < M_exit.
bool possession_threat(double d_rho, double d_t, double m_enter, double m_exit);

// eq. (2) with d_T from the closest opponent of rho in the frame (every robot track the
// world model keeps counts); no opponent means no threat.
PossessionThreat possession_threat(const world::WorldFrame& frame, const world::RobotState& rho,
                                   const Vec2& ball, const SkillsConfig& cfg);

}  // namespace skillscope::skills
