// The rollout's two halves inside the simulator library: the logged start placed in a world
// (both models), and the team-play model (RolloutOpponent::kPlay, docs/compare.md).
#pragma once

#include <cstdint>

#include "core/sim/rollout/rollout.h"
#include "core/sim/sim_world.h"

namespace skillscope::sim {

// Every robot of the frame and the ball at their fused pose and velocity, moved by the
// rollout's jitter (the same draw for every variant), inside the walls.
void place_start(SimWorld& world, const RolloutStart& start, const RolloutParams& p,
                 std::uint64_t seed, std::uint64_t index);

// Both teams on the match's team controller from the logged frame (its sides, keepers and
// robots): the carrier's team on `skills` and its own play, the opponents on
// p.opponent_skills and theirs; the referee resumed from the logged state (a set piece is
// taken by its team); judged by PossessionJudge.
RolloutResult run_play_rollout(const RolloutStart& start, const skills::SkillsConfig& skills,
                               const RolloutParams& p, std::uint64_t seed, std::uint64_t index);

}  // namespace skillscope::sim
