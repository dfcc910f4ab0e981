// The passer approaches of the paper's Tables 2 and 3 by name, and the policy factory of
// each: the place where the skills engine's approaches plug into the episode runner.
#pragma once

#include <optional>
#include <string_view>

#include "core/common/result.h"
#include "core/sim/episode_runner.h"
#include "core/skills/skills_config.h"

namespace skillscope::sim {

// A-not-D only, D_R only, D_M only, the full SDA, and the baseline "kick at once".
enum class Approach { kAlignNonDribbling, kDribblingRotate, kDribblingMove, kSda, kKick };

// "and", "dr", "dm", "sda", "kick".
std::string_view approach_name(Approach a);
std::optional<Approach> approach_from_name(std::string_view name);

// The policy for an approach: the baseline kick, or a SkillActor running the skills
// engine (one maneuvering skill plus K, or the full SDA) toward rho2 each control step.
// `skills` configures the skills engine's approaches (a skill variant is a config).
Result<PolicyFactory> policy_for(
    Approach a, const skills::SkillsConfig& skills = skills::SkillsConfig::defaults());

}  // namespace skillscope::sim
