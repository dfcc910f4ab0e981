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
// "K", "AnotD", "DR", "DM": the spelling the analyzers and the store use.
const char* skill_name(Skill s);

// What a skill asks of the robot's controller this step.
struct SkillCommand {
  Vec2 target_location = Vec2::Zero();  // m
  double target_angle = 0;              // rad, (-pi, pi]
  bool dribbler = false;
  std::optional<double> kick_speed;  // m/s; nullopt: do not kick
  std::vector<Vec2> path;            // waypoints ending at the skill's goal (may be empty)
  // Set by the skills that prescribe a motion, not only a pose: D_R's s = omega R and
  // omega, D_M's turn in place.
  std::optional<Vec2> velocity;            // m/s
  std::optional<double> angular_velocity;  // rad/s, signed (CCW positive)
};

// State a robot's skills carry from one frame to the next: D_M's ERRT waypoint cache.
// The caller owns one per robot and passes it in and out, so skills stay pure functions.
struct SkillState {
  std::vector<Vec2> waypoint_cache;
  // D_M's direction of an in-place rotation under way (+1 CCW, -1 CW, 0 none): kept until
  // the rotation ends, so that a threat or a new ERRT path seen mid-turn cannot make the
  // robot reverse every step.
  int turn_direction = 0;
  void reset() {
    waypoint_cache.clear();
    turn_direction = 0;
  }
};

}  // namespace skillscope::skills
