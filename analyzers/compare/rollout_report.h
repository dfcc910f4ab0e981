// The counterfactual rollouts of `skillscope compare --rollouts` (docs/compare.md) as the
// analyzers see them: per divergent span, each side's rollout ends, per variant the success
// probability with a 95% Wilson interval, and the paired difference with its interval, per
// span and pooled. The simulator plays the rollouts (core/sim/rollout); this part only
// counts, so the analyzers stay free of the simulator.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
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
  std::uint64_t counted() const;    // possessions counted: n - timeouts
  double rate() const;              // successes / counted; 0 when none counted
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

// One side's rollouts of a span beside their ends: [k] ended by a kick of the carrier's
// team (its pass resolved), a goal, the horizon.
struct RolloutFlags {
  std::vector<std::uint8_t> kicked, scored, at_horizon;
};

// What kind of divergence a span is: the variants chose different skills, or (commands) the
// same skill with commands that differ beyond the comparison's tolerance.
enum class DivergenceKind { kChoice, kCommand };
const char* divergence_kind_name(DivergenceKind k);  // "choice", "command"

struct SpanRollouts {
  std::size_t log = 0;               // index into ComparisonReport::logs
  std::size_t variant = 1;           // the pair: the baseline against variant `variant`
  std::size_t log_rank = 0;          // the span's rank among its log's spans of the pair (1-based)
  std::size_t rank = 0;              // its rank among the pair's rolled-out possessions (1-based)
  DivergentSpan span;                // the first divergent span of its possession
  std::size_t possession_spans = 1;  // divergent spans in that possession
  DivergenceKind kind = DivergenceKind::kChoice;
  std::vector<world::RolloutEnd> baseline, variant_ends;  // [k]
  RolloutFlags baseline_flags, variant_flags;
  std::optional<std::string> not_started;  // why no rollout could start (no ball, ...)
};

struct RolloutSettings {
  int rollouts = 0;      // K per span and side
  double horizon = 0;    // s
  std::string opponent;  // play, drive, clear, mix
  int pressers = 0;
  std::uint64_t seed = 0;
  std::size_t budget = 0;  // divergent possessions rolled out per pair at most
};

// How a pair's possessions were chosen: all divergent possessions when at most `budget`,
// else a uniform random sample of `budget` of them.
struct PairSampling {
  std::size_t variant = 1;
  std::size_t divergent_possessions = 0;  // over all logs
  std::size_t sampled = 0;
  std::uint64_t team_possessions = 0;  // of the compared team(s), over all logs
};

struct RolloutReport {
  RolloutSettings settings;
  std::vector<SpanRollouts> spans;     // by variant, then rank
  std::vector<PairSampling> sampling;  // per pair
};

// A ratio pooled over clusters (the rolled-out possessions): sum num / sum den per side, the
// difference variant - baseline, and the cluster-robust interval (linearised ratio
// estimators, the possessions the sampled units): d +- z sqrt(S/(S-1) sum_s e_s^2), e_s =
// (num_v,s - R_v den_v,s) / D_v - (num_b,s - R_b den_b,s) / D_b; from two clusters on, and
// never narrower than Newcombe's interval for two independent proportions over all.
struct ClusterCounts {
  double num_b = 0, den_b = 0, num_v = 0, den_v = 0;
};
struct RatioDifference {
  double den_b = 0, den_v = 0;
  std::optional<double> rate_b, rate_v, diff;
  Interval ci{-1, 1};
};
RatioDifference ratio_difference(const std::vector<ClusterCounts>& clusters, double z = kZ95);
// Newcombe's interval (square-and-add of Wilson) for the difference of two independent
// proportions, variant - baseline.
Interval newcombe_unpaired(std::uint64_t kept_b, std::uint64_t n_b, std::uint64_t kept_v,
                           std::uint64_t n_v, double z = kZ95);

// The counts of one side of a span: possessions counted (ends that are not kTimeout) and
// kept (completed or kept); kicks (ended by a kick) and completed.
ClusterCounts kept_counts(const SpanRollouts& s);
ClusterCounts pass_counts(const SpanRollouts& s);

// Tables `rollouts` (per span and side), `rollout_differences` (per span, then pooled over
// the pair's spans) and `rollout_estimate` (per pair: the estimand of docs/compare.md, per
// divergent possession and per possession of the team, with the sampling and what could not
// start).
std::vector<report::Table> rollout_tables(const ComparisonReport& r, const RolloutReport& rollouts);

}  // namespace skillscope::analyzers
