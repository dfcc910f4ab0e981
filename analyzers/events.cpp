#include "analyzers/events.h"

namespace skillscope::analyzers {

std::optional<skills::Skill> as_skill(ObservedSkill s) {
  switch (s) {
    case ObservedSkill::kKick: return skills::Skill::kKick;
    case ObservedSkill::kAlignNonDribbling: return skills::Skill::kAlignNonDribbling;
    case ObservedSkill::kDribblingRotate: return skills::Skill::kDribbleRotate;
    case ObservedSkill::kDribblingMove: return skills::Skill::kDribbleMove;
    case ObservedSkill::kNone: return std::nullopt;
  }
  return std::nullopt;
}

const char* to_string(ObservedSkill s) {
  const auto skill = as_skill(s);
  return skill ? skills::skill_name(*skill) : "none";
}

const char* to_string(EpisodeEnd e) {
  switch (e) {
    case EpisodeEnd::kKicked: return "kicked";
    case EpisodeEnd::kLost: return "lost";
    case EpisodeEnd::kStopped: return "stopped";
  }
  return "stopped";
}

}  // namespace skillscope::analyzers
