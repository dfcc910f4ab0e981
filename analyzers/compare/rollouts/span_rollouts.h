// The counterfactual rollouts of a comparison's divergent possessions (`skillscope compare
// --rollouts K`, docs/compare.md, "Rollouts"): groups each pair's divergent spans into the
// team's possessions, takes all of them or a uniform random sample within the budget, reads
// each possession's first divergent frame from its log again, plays K paired rollouts per
// variant in the simulator and hands the counts to the report
// (analyzers/compare/rollout_report.h). The part of compare that links the simulator, so
// that the command and the GUI's variant view run the same orchestration.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/compare/compare_report.h"
#include "analyzers/compare/rollout_report.h"
#include "core/common/result.h"
#include "core/sim/rollout/rollout.h"
#include "core/skills/skills_config.h"
#include "core/world/world_options.h"

namespace skillscope::analyzers {

struct SpanRolloutOptions {
  int rollouts = 20;                     // K per possession and variant
  std::size_t max_spans = 100;           // the budget: divergent possessions per pair
  std::uint64_t seed = 1;                // of the rollouts and of the sample
  unsigned jobs = 1;                     // threads; the results do not depend on it
  std::optional<world::TeamColor> team;  // the compared carriers' team (nullopt: both)
  sim::RolloutParams params;             // horizon, opponent, pressers and the simulator's settings
};

// The divergent possessions of pair v (baseline against variant v) over all logs: its spans
// grouped by log, team and the team's possession they lie in (LogComparison::possessions),
// each possession by its earliest span. All of them when at most `max_spans`, else a uniform
// random sample of `max_spans` drawn from `seed`; in log order, then time; log, log_rank,
// rank and possession_spans filled. `population`: the number of divergent possessions.
std::vector<SpanRollouts> pick_spans(const ComparisonReport& report, std::size_t v,
                                     std::size_t max_spans, std::uint64_t seed = 1,
                                     std::size_t* population = nullptr);

// Fails when a log cannot be read again.
Result<RolloutReport> run_span_rollouts(const ComparisonReport& report,
                                        const std::vector<skills::SkillsConfig>& variants,
                                        const world::WorldOptions& world,
                                        const SpanRolloutOptions& options);

}  // namespace skillscope::analyzers
