// The four skills of section 3.2 as pure functions of (frame, robot rho, target pt,
// config, state, random generator) to a command. A frame without a ball gives a command
// to hold position.
#pragma once

#include "core/skills/geometry.h"
#include "core/skills/rng.h"
#include "core/skills/skill.h"
#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"

namespace skillscope::skills {

// Algorithm 2's ball test, in rho's frame R_b = B_loc - R_loc:
// B_front = R_b.x > 0, B_close = R_b.x < r_rho + 2 r_b, B_on_dribbler = |R_b.y| <= w / 2.
struct BallContact {
  bool front = false, close = false, on_dribbler = false;
  // The paper prints B_lost = not(B_front or B_close or B_on_dribbler); a ball far behind
  // the robot would then count as held, so all three must hold: lost = not(front and
  // close and on_dribbler).
  bool lost() const { return !(front && close && on_dribbler); }
};
BallContact ball_contact(const world::RobotState& rho, const Vec2& ball, const SkillsConfig& cfg);

// eq. (5): phi = atan(omega^2 R / (mu g)).
double dribble_heading_offset(double omega, double radius, double mu, double g);

// K: stay on the ball facing pt, dribbler on, kick at the pass speed (the maximum for a
// shot, i.e. a target in the mouth of the goal rho attacks).
SkillCommand kick(const world::WorldFrame& frame, const world::RobotState& rho, const Vec2& target,
                  const SkillsConfig& cfg);

// A-not-D: drive to p_b + (p_b - p_t) r_rho / |p_b - p_t| facing pt, dribbler off, around
// the ball on a circle when the straight way would hit it (section 3.2, Fig. 4).
SkillCommand align_non_dribbling(const world::WorldFrame& frame, const world::RobotState& rho,
                                 const Vec2& target, const SkillsConfig& cfg);

// D_R: approach p_b + (p_rho - p_b) r_rho / |p_rho - p_b| facing the ball; with the ball
// on the dribbler, rotate about it toward pt at omega with s = omega R, the heading
// leading the ball's bearing by phi of eq. (5) in the turning direction (section 3.3).
SkillCommand dribble_rotate(const world::WorldFrame& frame, const world::RobotState& rho,
                            const Vec2& target, const SkillsConfig& cfg);

// D_M, Algorithm 2: a lost ball means an ERRT path to the ball; beyond alpha or within
// D_min of P1, rotate in place (opposite to a turning threat); else step to P1 turning by
// gamma of the heading error, at most at the dribbling speed. `state` carries the ERRT
// waypoint cache.
SkillCommand dribble_move(const world::WorldFrame& frame, const world::RobotState& rho,
                          const Vec2& target, const SkillsConfig& cfg, SkillState& state, Rng& rng);

// TurningThreat of Algorithm 2: an opponent within turning_threat_distance of rho on the
// side rho turns toward (direction +1 CCW, -1 CW).
bool turning_threat(const world::WorldFrame& frame, const world::RobotState& rho, int direction,
                    const SkillsConfig& cfg);

// Runs one skill; the simulator calls this each control step.
SkillCommand run_skill(Skill skill, const world::WorldFrame& frame, const world::RobotState& rho,
                       const Vec2& target, const SkillsConfig& cfg, SkillState& state, Rng& rng);

}  // namespace skillscope::skills
