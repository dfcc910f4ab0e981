#include "core/sim/approaches.h"

#include <array>
#include <memory>
#include <string>

#include "core/sim/kick_policy.h"
#include "core/sim/skill_actor.h"

namespace skillscope::sim {
namespace {
struct Entry {
  Approach approach;
  std::string_view name;
};
constexpr std::array<Entry, 5> kEntries = {{{Approach::kAlignNonDribbling, "and"},
                                            {Approach::kDribblingRotate, "dr"},
                                            {Approach::kDribblingMove, "dm"},
                                            {Approach::kSda, "sda"},
                                            {Approach::kKick, "kick"}}};
}  // namespace

std::string_view approach_name(Approach a) {
  for (const Entry& e : kEntries) {
    if (e.approach == a) return e.name;
  }
  return "unknown";
}

std::optional<Approach> approach_from_name(std::string_view name) {
  for (const Entry& e : kEntries) {
    if (e.name == name) return e.approach;
  }
  return std::nullopt;
}

Result<PolicyFactory> policy_for(Approach a, const skills::SkillsConfig& skills) {
  if (a == Approach::kKick) {
    return PolicyFactory([](const ExperimentParams& p) -> std::unique_ptr<Actor> {
      return std::make_unique<KickPolicy>(p.sim, p.kick_policy);
    });
  }
  std::optional<skills::Skill> fixed;
  if (a == Approach::kAlignNonDribbling) fixed = skills::Skill::kAlignNonDribbling;
  if (a == Approach::kDribblingRotate) fixed = skills::Skill::kDribbleRotate;
  if (a == Approach::kDribblingMove) fixed = skills::Skill::kDribbleMove;
  return PolicyFactory([fixed, skills](const ExperimentParams&) -> std::unique_ptr<Actor> {
    return std::make_unique<SkillActor>(fixed, skills);
  });
}

}  // namespace skillscope::sim
