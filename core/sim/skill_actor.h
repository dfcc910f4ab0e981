// An Actor driven by the skills engine: one fixed skill (A-not-D, D_R or D_M only) or the
// full SDA (Algorithm 1) choosing among the four, toward the context's pass target or the
// planner's best target.
#pragma once

#include <optional>
#include <string>

#include "core/sim/actor.h"
#include "core/skills/skill.h"
#include "core/skills/skills_config.h"

namespace skillscope::sim {

class SkillActor final : public Actor {
 public:
  enum class TargetSource { kContext, kPlanner };

  // `fixed`: that skill on every step except K: for A-not-D once aligned (eq. (1)), the
  // previous team's rule; for D_R and D_M when Algorithm 1 would kick (E(pt) > delta and
  // A). nullopt: the SDA (Algorithm 1) decides each step.
  SkillActor(std::optional<skills::Skill> fixed, const skills::SkillsConfig& cfg,
             TargetSource targets = TargetSource::kContext);

  RobotCommand act(const ActorContext& ctx) override;
  std::string_view name() const override { return name_; }

 private:
  std::optional<skills::Skill> fixed_;
  skills::SkillsConfig cfg_;
  TargetSource targets_;
  skills::SkillState state_;
  std::uint64_t steps_ = 0;
  std::string name_;
};

}  // namespace skillscope::sim
