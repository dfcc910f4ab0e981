#include "analyzers/compare/shared_targets.h"

namespace skillscope::analyzers {

std::optional<skills::Target> SharedTargets::target(const world::WorldFrame& frame,
                                                    const world::RobotState& rho,
                                                    const skills::SkillsConfig& cfg) const {
  if (users_ <= 1) return inner_.target(frame, rho, cfg);
  const Key key{frame.index, rho.team, rho.id};
  {
    std::lock_guard lock(mu_);
    if (auto it = entries_.find(key); it != entries_.end()) {
      auto t = it->second.target;
      if (++it->second.uses == users_) entries_.erase(it);
      return t;
    }
  }
  // Computed outside the lock: two variants asking at once both compute the same value.
  auto t = inner_.target(frame, rho, cfg);
  std::lock_guard lock(mu_);
  auto [it, inserted] = entries_.try_emplace(key, Entry{t, 0});
  if (++it->second.uses == users_) entries_.erase(it);
  return t;
}

}  // namespace skillscope::analyzers
