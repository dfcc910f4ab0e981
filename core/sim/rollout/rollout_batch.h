// Many rollouts at once: K seeded rollouts of every variant from every start, the same seeds
// for every variant (paired), on `jobs` threads, with results that do not depend on `jobs`.
#pragma once

#include <cstdint>
#include <vector>

#include "core/sim/rollout/rollout.h"

namespace skillscope::sim {

struct RolloutBatch {
  std::vector<RolloutStart> starts;
  std::vector<skills::SkillsConfig> variants;
  int rollouts = 20;       // K per start and variant
  std::uint64_t seed = 1;  // start s, rollout k: run_rollout(..., mix_seed(seed, s), k)
  RolloutParams params;
};

// [start][variant][k]; a start that cannot be rolled out (can_roll_out) gets no results.
std::vector<std::vector<std::vector<RolloutResult>>> run_rollouts(const RolloutBatch& batch,
                                                                  unsigned jobs);

}  // namespace skillscope::sim
