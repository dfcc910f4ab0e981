// The four skills of section 3.2, the command a skill produces, and the state a skill
// carries between frames.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/skills/geometry.h"

namespace skillscope::skills {

enum class Skill : std::uint8_t {
  kKick,               // K
  kAlignNonDribbling,  // A-not-D
  kDribbleRotate,      // D_R
  kDribbleMove,        // D_M
};
const char* skill_name(Skill s);  // "K", "A_ND", "D_R", "D_M"

// What a skill asks of the robot's controller this step.
struct SkillCommand {
  Vec2 target_location = Vec2::Zero();  // m
  double target_angle = 0;              // rad, (-pi, pi]
  bool dribbler = false;
  std::optional<double> kick_speed;     // m/s; nullopt: do not kick
  std::vector<Vec2> path;               // waypoints ending at the skill's goal (may be empty)
  // Set by the skills that prescribe a motion, not only a pose: D_R's s = omega R and
  // omega, D_M's turn in place.
  std::optional<Vec2> velocity;         // m/s
  std::optional<double> angular_velocity;  // rad/s, signed (CCW positive)
};

// State a robot's skills carry from one frame to the next: D_M's ERRT waypoint cache.
// The caller owns one per robot and passes it in and out, so skills stay pure functions.
struct SkillState {
  std::vector<Vec2> waypoint_cache;
  void reset() { waypoint_cache.clear(); }
};

}  // namespace skillscope::skills
