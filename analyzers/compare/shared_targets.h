// One planner target per (frame, carrier) for several variants whose targets must be the
// same (their configs differ only in Algorithm 1's and eq. (1), (2)'s parameters, which
// the planner does not read): the first variant to ask computes it, the others wait for it and
// reuse it (the variants run in step, so they would otherwise compute it at the same moment).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>

#include "core/skills/target.h"

namespace skillscope::analyzers {

class SharedTargets final : public skills::TargetProvider {
 public:
  // `users`: how many variants ask for each (frame, carrier); an entry is dropped once
  // all of them had it, so memory stays bounded by how far apart the variants run.
  SharedTargets(const skills::TargetProvider& inner, std::size_t users)
      : inner_(inner), users_(users) {}

  std::optional<skills::Target> target(const world::WorldFrame& frame, const world::RobotState& rho,
                                       const skills::SkillsConfig& cfg) const override;

 private:
  using Key = std::tuple<std::uint64_t, world::TeamColor, std::uint32_t>;
  struct Entry {
    std::optional<skills::Target> target;
    bool ready = false;  // false while the first variant to ask computes it
    std::size_t uses = 0;
  };
  const skills::TargetProvider& inner_;
  std::size_t users_;
  mutable std::mutex mu_;
  mutable std::condition_variable ready_;
  mutable std::map<Key, Entry> entries_;
};

}  // namespace skillscope::analyzers
