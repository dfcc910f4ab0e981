#include "analyzers/compare/rollout_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace skillscope::analyzers {
namespace {

using report::Cell;
using report::Table;

Cell count(std::uint64_t n) { return static_cast<std::int64_t>(n); }

constexpr const char* kRolloutNote =
    "Counterfactual rollouts: the simulator started from the fused frame at the span's start, the "
    "carrier playing each variant, the opponents nearest the ball pressing it; success: a "
    "completed "
    "pass or the ball kept at the horizon. A simulated effect, as good as the simulator's model of "
    "the robots and opponents.";

void add_side(Table& t, const std::string& scope, const std::string& pair, const SpanRollouts& s,
              const char* side, const std::string& name, const std::vector<world::RolloutEnd>& e) {
  const RolloutTally c = tally(e);
  std::vector<Cell> row{scope,
                        pair,
                        count(s.rank),
                        std::string(world::team_name(s.span.team)),
                        count(s.span.robot),
                        s.span.t_start,
                        std::string(side),
                        name,
                        count(c.n())};
  for (auto n : c.ends) row.push_back(count(n));
  const Interval ci = c.ci();
  row.insert(row.end(), {c.n() ? Cell(c.rate()) : Cell(), ci.lo, ci.hi});
  t.rows.push_back(std::move(row));
}

void add_difference(Table& t, const std::string& scope, const std::string& pair, Cell rank,
                    const PairedCounts& c, const PairedDifference& d) {
  const double n = static_cast<double>(c.n());
  t.rows.push_back({scope, pair, rank, count(c.n()),
                    n > 0 ? Cell((c.both + c.baseline_only) / n) : Cell(),
                    n > 0 ? Cell((c.both + c.variant_only) / n) : Cell(),
                    n > 0 ? Cell(d.diff) : Cell(), d.ci.lo, d.ci.hi});
}

}  // namespace

std::uint64_t RolloutTally::n() const {
  std::uint64_t s = 0;
  for (auto c : ends) s += c;
  return s;
}
std::uint64_t RolloutTally::successes() const {
  return ends[static_cast<int>(world::RolloutEnd::kCompleted)] +
         ends[static_cast<int>(world::RolloutEnd::kKept)];
}
double RolloutTally::rate() const {
  return n() ? static_cast<double>(successes()) / static_cast<double>(n()) : 0.0;
}
Interval RolloutTally::ci() const { return wilson_interval(successes(), n()); }

RolloutTally tally(const std::vector<world::RolloutEnd>& ends) {
  RolloutTally t;
  for (auto e : ends) ++t.ends[static_cast<int>(e)];
  return t;
}

void PairedCounts::add(const PairedCounts& o) {
  both += o.both;
  baseline_only += o.baseline_only;
  variant_only += o.variant_only;
  neither += o.neither;
}

PairedCounts paired_counts(const std::vector<world::RolloutEnd>& baseline,
                           const std::vector<world::RolloutEnd>& variant) {
  PairedCounts c;
  for (std::size_t k = 0; k < baseline.size() && k < variant.size(); ++k) {
    const bool b = world::rollout_success(baseline[k]), v = world::rollout_success(variant[k]);
    (b ? (v ? c.both : c.baseline_only) : (v ? c.variant_only : c.neither)) += 1;
  }
  return c;
}

PairedDifference paired_difference(const PairedCounts& c, double z) {
  PairedDifference d;
  d.n = c.n();
  if (d.n == 0) return d;
  const double n = static_cast<double>(d.n);
  const double a = c.both, b = c.variant_only, cc = c.baseline_only, dd = c.neither;
  // p1: the variant's rate, p2: the baseline's; theta = p1 - p2.
  const double p1 = (a + b) / n, p2 = (a + cc) / n;
  const Interval w1 = wilson_interval(c.both + c.variant_only, d.n, z);
  const Interval w2 = wilson_interval(c.both + c.baseline_only, d.n, z);
  const double denom = (a + b) * (cc + dd) * (a + cc) * (b + dd);
  const double phi = denom > 0 ? (a * dd - b * cc) / std::sqrt(denom) : 0.0;
  const double l1 = p1 - w1.lo, u1 = w1.hi - p1, l2 = p2 - w2.lo, u2 = w2.hi - p2;
  d.diff = p1 - p2;
  const double delta = std::sqrt(std::max(0.0, l1 * l1 - 2 * phi * l1 * u2 + u2 * u2));
  const double eps = std::sqrt(std::max(0.0, u1 * u1 - 2 * phi * u1 * l2 + l2 * l2));
  d.ci = {std::max(-1.0, d.diff - delta), std::min(1.0, d.diff + eps)};
  return d;
}

PairedDifference pooled_difference(const std::vector<PairedCounts>& spans, double z) {
  PairedCounts all;
  for (const auto& c : spans) all.add(c);
  PairedDifference d = paired_difference(all, z);
  std::size_t used = 0;
  for (const auto& c : spans) used += c.n() > 0;
  if (used < 2) return d;
  const double n = static_cast<double>(all.n()), s = static_cast<double>(used);
  double var = 0;
  for (const auto& c : spans) {
    if (c.n() == 0) continue;
    const double ns = static_cast<double>(c.n());
    const double ds =
        (static_cast<double>(c.variant_only) - static_cast<double>(c.baseline_only)) / ns;
    var += (ns / n) * (ns / n) * (ds - d.diff) * (ds - d.diff);
  }
  const double half = z * std::sqrt(s / (s - 1) * var);
  d.ci.lo = std::max(-1.0, std::min(d.ci.lo, d.diff - half));
  d.ci.hi = std::min(1.0, std::max(d.ci.hi, d.diff + half));
  return d;
}

std::vector<report::Table> rollout_tables(const ComparisonReport& r,
                                          const RolloutReport& rollouts) {
  const auto& st = rollouts.settings;
  char horizon[32];
  std::snprintf(horizon, sizeof horizon, "%g", st.horizon);
  const std::string settings = std::to_string(st.rollouts) + " rollouts per span and variant, " +
                               "horizon " + horizon + " s, " + std::to_string(st.pressers) +
                               " pressing opponents (" + st.opponent + "), seed " +
                               std::to_string(st.seed) + ".";
  Table per_side{
      "rollouts",
      "Counterfactual rollouts per divergent span",
      {"scope", "pair", "rank", "team", "robot", "t_start", "side", "variant", "rollouts"},
      {},
      std::string(kRolloutNote) + " " + settings};
  for (int i = 0; i < world::kRolloutEndCount; ++i)
    per_side.columns.push_back(world::to_string(static_cast<world::RolloutEnd>(i)));
  per_side.columns.insert(per_side.columns.end(), {"success", "ci_lo", "ci_hi"});
  Table diff{"rollout_differences",
             "Paired differences of the rollouts (variant - baseline)",
             {"scope", "pair", "rank", "pairs", "baseline_success", "variant_success", "difference",
              "ci_lo", "ci_hi"},
             {},
             "Rollout k of both sides shares its seed; 95% interval of the paired difference "
             "(Newcombe's hybrid score). rank `all`: pooled over the pair's spans, its interval "
             "the wider of that over all pairs and the spans-as-clusters one (the rollouts of a "
             "span share its start, so they are not independent)."};
  for (std::size_t v = 1; v < r.variants.size(); ++v) {
    const std::string pair = r.variants[0].name + " vs " + r.variants[v].name;
    PairedCounts pooled;
    std::vector<PairedCounts> per_span;
    for (const auto& s : rollouts.spans) {
      if (s.variant != v) continue;
      const std::string scope = s.log < r.logs.size() ? r.logs[s.log].log.path : std::string();
      add_side(per_side, scope, pair, s, "baseline", r.variants[0].name, s.baseline);
      add_side(per_side, scope, pair, s, "variant", r.variants[v].name, s.variant_ends);
      const PairedCounts c = paired_counts(s.baseline, s.variant_ends);
      add_difference(diff, scope, pair, count(s.rank), c, paired_difference(c));
      pooled.add(c);
      per_span.push_back(c);
    }
    add_difference(diff, "all spans", pair, std::string("all"), pooled,
                   pooled_difference(per_span));
  }
  return {per_side, diff};
}

}  // namespace skillscope::analyzers
