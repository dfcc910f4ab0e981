// The skills engine replayed on possession episodes: the threat P (eq. (2)) on an episode's
// first frame, and the SDA (Algorithm 1) for the hindsight and the planner targets.
#pragma once

#include "analyzers/episode_tracker.h"
#include "core/skills/skills_config.h"
#include "core/skills/target.h"

namespace skillscope::analyzers {

// A pass as the skills' hindsight target sees it: kicker, time, where the ball ended, the
// receiver when the pass was completed, and whether it was a shot. `decisions --target
// hindsight` and the episodes' hindsight SDA choice both use it.
skills::KickTarget kick_target(const PassEvent& pass);

// The hindsight target is skills::hindsight_target of the episode's kick (kick_target);
// the planner target is skills::PlannerTargets'.
EpisodeEvaluator make_skill_evaluator(const skills::SkillsConfig& cfg);

}  // namespace skillscope::analyzers
