// The Skill Decision Algorithm (Algorithm 1) and a decision with the values behind it.
#pragma once

#include <optional>
#include <string>

#include "core/skills/alignment.h"
#include "core/skills/pass_evaluation.h"
#include "core/skills/skill.h"
#include "core/skills/target.h"

namespace skillscope::skills {

// Which branch of Algorithm 1 chose the skill.
enum class SdaBranch : std::uint8_t {
  kLowSuccess,  // E(pt) <= delta: D_M, move the ball to improve E
  kAligned,     // A: K
  kThreat,      // not A, P: D_R, grab the ball before it is stolen
  kNoThreat,    // not A, not P: A-not-D, time to align nicely
};
const char* sda_branch_reason(SdaBranch b);

// Algorithm 1 itself.
Skill sda(double e, bool aligned, bool threat, double delta, SdaBranch* branch = nullptr);

struct Decision {
  Skill skill = Skill::kAlignNonDribbling;
  SdaBranch branch = SdaBranch::kNoThreat;
  Target target;
  PassEvaluation evaluation;  // E(pt) and its factors
  Alignment alignment;        // A, eq. (1)
  PossessionThreat threat;    // P, d_rho, d_T, eq. (2)
  // The skill is not Algorithm 1's: a rule of the config replaced it (kick_only, or
  // dribble_offensive_half_only with the ball in the carrier's own half). `branch` stays
  // the branch Algorithm 1 took.
  bool restricted = false;
};

// The skill after the config's rules on top of Algorithm 1: K everywhere under kick_only;
// A-not-D for D_R and D_M with the ball outside the offensive half under
// dribble_offensive_half_only (section 4, the Table 1 games).
Skill restrict_skill(Skill s, const world::WorldFrame& frame, world::TeamColor team,
                     const SkillsConfig& cfg);

// E(pt) for a target: a shot is scored by evaluate_shot, any other by evaluate_pass.
PassEvaluation evaluate_target(const world::WorldFrame& frame, const world::RobotState& rho,
                               const Target& target, const SkillsConfig& cfg);

// SDA for rho with target pt in this frame; nullopt when the frame has no ball.
std::optional<Decision> decide(const world::WorldFrame& frame, const world::RobotState& rho,
                               const Target& target, const SkillsConfig& cfg);

}  // namespace skillscope::skills
