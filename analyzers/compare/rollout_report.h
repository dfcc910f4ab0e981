// The counterfactual rollouts of `skillscope compare --rollouts` (docs/compare.md) as the
// analyzers see them: per divergent span, each side's rollout ends, per variant the success
// probability with a 95% Wilson interval, and the paired difference with its interval, per
// span and pooled. The simulator plays the rollouts (core/sim/rollout); this part only
// counts, so the analyzers stay free of the simulator.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "analyzers/compare/compare_report.h"
#include "analyzers/compare/wilson.h"
#include "analyzers/report/table_format.h"
#include "core/world/rollout_end.h"

namespace skillscope::analyzers {

// Counts of one side's rollouts.
struct RolloutTally {
  std::array<std::uint64_t, world::kRolloutEndCount> ends{};  // RolloutEnd order
  std::uint64_t n() const;
  std::uint64_t successes() const;  // completed + kept
  double rate() const;              // successes / n; 0 when n is 0
  Interval ci() const;              // Wilson, 95%
};
RolloutTally tally(const std::vector<world::RolloutEnd>& ends);

// Paired success indicators (rollout k of both sides shares its seed): the variant's rate
// minus the baseline's, with Newcombe's hybrid score interval for paired proportions
// (Newcombe 1998, method 10) at 95%.
struct PairedCounts {
  std::uint64_t both = 0, baseline_only = 0, variant_only = 0, neither = 0;
  std::uint64_t n() const { return both + baseline_only + variant_only + neither; }
  void add(const PairedCounts& o);
};
PairedCounts paired_counts(const std::vector<world::RolloutEnd>& baseline,
                           const std::vector<world::RolloutEnd>& variant);
struct PairedDifference {
  std::uint64_t n = 0;
  double diff = 0;  // variant - baseline
  Interval ci{-1, 1};
};
PairedDifference paired_difference(const PairedCounts& c, double z = kZ95);

// The difference pooled over spans (each span's pairs together), with an interval that
// also holds when the rollouts of one span are not independent (they share its start):
// the wider of the paired interval above over all pairs and the normal interval with the
// spans as clusters, d +- z * sqrt(S / (S - 1) * sum_s (n_s / N)^2 (d_s - d)^2) (the
// cluster-robust variance of a ratio estimator; used from two spans on).
PairedDifference pooled_difference(const std::vector<PairedCounts>& spans, double z = kZ95);

struct SpanRollouts {
  std::size_t log = 0;       // index into ComparisonReport::logs
  std::size_t variant = 1;   // the pair: the baseline against variant `variant`
  std::size_t log_rank = 0;  // the span's rank among its log's spans of the pair (1-based)
  std::size_t rank = 0;      // its rank among the pair's spans over all logs (1-based)
  DivergentSpan span;
  std::vector<world::RolloutEnd> baseline, variant_ends;  // [k]
};

struct RolloutSettings {
  int rollouts = 0;      // K per span and side
  double horizon = 0;    // s
  std::string opponent;  // drive, clear, mix
  int pressers = 0;
  std::uint64_t seed = 0;
};

struct RolloutReport {
  RolloutSettings settings;
  std::vector<SpanRollouts> spans;  // by variant, then rank
};

// Tables `rollouts` (per span and side) and `rollout_differences` (per span, then pooled
// over the pair's spans).
std::vector<report::Table> rollout_tables(const ComparisonReport& r, const RolloutReport& rollouts);

}  // namespace skillscope::analyzers
