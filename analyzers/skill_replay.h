// The skills engine replayed on possession episodes: the threat P (eq. (2)) on an episode's
// first frame, and the SDA (Algorithm 1) for the hindsight and the planner targets.
#pragma once

#include "analyzers/episode_tracker.h"
#include "core/skills/skills_config.h"

namespace skillscope::analyzers {

// The hindsight target is where the episode's kick went: the receiver's position for a
// completed pass (its kick end point otherwise), the goal centre for a shot.
EpisodeEvaluator make_skill_evaluator(const skills::SkillsConfig& cfg);

}  // namespace skillscope::analyzers
