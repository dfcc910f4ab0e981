// The counterfactual rollouts of a comparison's divergent spans (`skillscope compare
// --rollouts K`, docs/compare.md, "Rollouts"): picks each pair's longest spans over all
// logs, reads each span's first fused frame from its log again, plays K paired rollouts per
// variant in the simulator and hands the counts to the report
// (analyzers/compare/rollout_report.h). The part of compare that links the simulator, so
// that the command and the GUI's variant view run the same orchestration.
#pragma once

#include <cstdint>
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
  int rollouts = 20;            // K per span and variant
  std::size_t max_spans = 100;  // per pair, longest first over all logs
  std::uint64_t seed = 1;
  unsigned jobs = 1;          // threads; the results do not depend on it
  sim::RolloutParams params;  // horizon, opponent, pressers and the simulator's settings
};

// The spans of pair v (baseline against variant v), longest first over all logs (ties: log
// order, then rank in the log), at most `max_spans`; log and log_rank filled.
std::vector<SpanRollouts> pick_spans(const ComparisonReport& report, std::size_t v,
                                     std::size_t max_spans);

// Fails when a log cannot be read again.
Result<RolloutReport> run_span_rollouts(const ComparisonReport& report,
                                        const std::vector<skills::SkillsConfig>& variants,
                                        const world::WorldOptions& world,
                                        const SpanRolloutOptions& options);

}  // namespace skillscope::analyzers
