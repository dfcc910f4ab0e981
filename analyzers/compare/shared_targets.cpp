#include "analyzers/compare/shared_targets.h"

namespace skillscope::analyzers {

std::optional<skills::Target> SharedTargets::target(const world::WorldFrame& frame,
                                                    const world::RobotState& rho,
                                                    const skills::SkillsConfig& cfg) const {
  if (users_ <= 1) return inner_.target(frame, rho, cfg);
  const Key key{frame.index, rho.team, rho.id};
  std::unique_lock lock(mu_);
  auto [it, first] = entries_.try_emplace(key);
  if (first) {
    // Computed outside the lock; std::map keeps `it` valid while others insert.
    lock.unlock();
    auto t = inner_.target(frame, rho, cfg);
    lock.lock();
    it->second.target = std::move(t);
    it->second.ready = true;
    ready_.notify_all();
  } else {
    ready_.wait(lock, [&] { return it->second.ready; });
  }
  auto t = it->second.target;
  if (++it->second.uses == users_) entries_.erase(it);
  return t;
}

}  // namespace skillscope::analyzers
