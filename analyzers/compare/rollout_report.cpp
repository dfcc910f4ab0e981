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
    "Counterfactual rollouts: the simulator started from the fused frame at the start of the "
    "possession's first divergent span, the carrier's team playing each variant (opponents: "
    "see the settings), until the possession ended; success: kept (a completed pass, a goal, "
    "a kick the team got back, or the ball held at the horizon); `timeout`: no possession "
    "counted (the horizon with the ball loose, the opponents taking a loose ball, the ball out "
    "without a kick), left out of the rate. A simulated effect, as good as the simulator's "
    "model of the robots and opponents.";

void add_side(Table& t, const std::string& scope, const std::string& pair, const SpanRollouts& s,
              const char* side, const std::string& name, const std::vector<world::RolloutEnd>& e) {
  const RolloutTally c = tally(e);
  std::vector<Cell> row{scope,
                        pair,
                        count(s.rank),
                        std::string(divergence_kind_name(s.kind)),
                        std::string(world::team_name(s.span.team)),
                        count(s.span.robot),
                        s.span.t_start,
                        std::string(side),
                        name,
                        count(c.n())};
  for (auto n : c.ends) row.push_back(count(n));
  const Interval ci = c.ci();
  row.insert(row.end(), {c.counted() ? Cell(c.rate()) : Cell(), ci.lo, ci.hi});
  t.rows.push_back(std::move(row));
}

Cell opt(const std::optional<double>& v) { return v ? Cell(*v) : Cell(); }

}  // namespace

const char* divergence_kind_name(DivergenceKind k) {
  return k == DivergenceKind::kCommand ? "command" : "choice";
}

Interval newcombe_unpaired(std::uint64_t kept_b, std::uint64_t n_b, std::uint64_t kept_v,
                           std::uint64_t n_v, double z) {
  if (n_b == 0 || n_v == 0) return {-1, 1};
  const double pb = static_cast<double>(kept_b) / static_cast<double>(n_b);
  const double pv = static_cast<double>(kept_v) / static_cast<double>(n_v);
  const Interval wb = wilson_interval(kept_b, n_b, z), wv = wilson_interval(kept_v, n_v, z);
  const double d = pv - pb;
  const double lo = d - std::sqrt((pv - wv.lo) * (pv - wv.lo) + (wb.hi - pb) * (wb.hi - pb));
  const double hi = d + std::sqrt((wv.hi - pv) * (wv.hi - pv) + (pb - wb.lo) * (pb - wb.lo));
  return {std::max(-1.0, lo), std::min(1.0, hi)};
}

RatioDifference ratio_difference(const std::vector<ClusterCounts>& clusters, double z) {
  RatioDifference r;
  double nb = 0, nv = 0;
  std::size_t used = 0;
  for (const auto& c : clusters) {
    nb += c.num_b;
    nv += c.num_v;
    r.den_b += c.den_b;
    r.den_v += c.den_v;
    used += c.den_b > 0 || c.den_v > 0;
  }
  if (r.den_b > 0) r.rate_b = nb / r.den_b;
  if (r.den_v > 0) r.rate_v = nv / r.den_v;
  if (!r.rate_b || !r.rate_v) return r;
  r.diff = *r.rate_v - *r.rate_b;
  auto u = [](double x) { return static_cast<std::uint64_t>(std::llround(x)); };
  r.ci = newcombe_unpaired(u(nb), u(r.den_b), u(nv), u(r.den_v), z);
  if (used < 2) return r;
  double var = 0;
  for (const auto& c : clusters) {
    const double e =
        (c.num_v - *r.rate_v * c.den_v) / r.den_v - (c.num_b - *r.rate_b * c.den_b) / r.den_b;
    var += e * e;
  }
  const double s = static_cast<double>(used);
  const double half = z * std::sqrt(s / (s - 1) * var);
  r.ci.lo = std::max(-1.0, std::min(r.ci.lo, *r.diff - half));
  r.ci.hi = std::min(1.0, std::max(r.ci.hi, *r.diff + half));
  return r;
}

namespace {
void count_side(const std::vector<world::RolloutEnd>& ends, const RolloutFlags& f, bool pass,
                double& num, double& den) {
  for (std::size_t k = 0; k < ends.size(); ++k) {
    const world::RolloutEnd e = ends[k];
    if (pass) {
      if (k < f.kicked.size() && f.kicked[k]) {
        den += 1;
        num += e == world::RolloutEnd::kCompleted;
      }
    } else if (e != world::RolloutEnd::kTimeout) {
      den += 1;
      num += world::rollout_success(e);
    }
  }
}
}  // namespace

ClusterCounts kept_counts(const SpanRollouts& s) {
  ClusterCounts c;
  count_side(s.baseline, s.baseline_flags, false, c.num_b, c.den_b);
  count_side(s.variant_ends, s.variant_flags, false, c.num_v, c.den_v);
  return c;
}

ClusterCounts pass_counts(const SpanRollouts& s) {
  ClusterCounts c;
  count_side(s.baseline, s.baseline_flags, true, c.num_b, c.den_b);
  count_side(s.variant_ends, s.variant_flags, true, c.num_v, c.den_v);
  return c;
}

std::uint64_t RolloutTally::n() const {
  std::uint64_t s = 0;
  for (auto c : ends) s += c;
  return s;
}
std::uint64_t RolloutTally::successes() const {
  return ends[static_cast<int>(world::RolloutEnd::kCompleted)] +
         ends[static_cast<int>(world::RolloutEnd::kKept)];
}
std::uint64_t RolloutTally::counted() const {
  return n() - ends[static_cast<int>(world::RolloutEnd::kTimeout)];
}
double RolloutTally::rate() const {
  return counted() ? static_cast<double>(successes()) / static_cast<double>(counted()) : 0.0;
}
Interval RolloutTally::ci() const { return wilson_interval(successes(), counted()); }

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
  const std::string opponents =
      st.opponent == "play"
          ? std::string("both teams on the match's team play, each with its own play")
          : std::to_string(st.pressers) + " pressing opponents (" + st.opponent + ")";
  const std::string settings = std::to_string(st.rollouts) +
                               " rollouts per possession and variant, horizon " + horizon + " s, " +
                               opponents + ", at most " + std::to_string(st.budget) +
                               " possessions per pair, seed " + std::to_string(st.seed) + ".";
  Table per_side{
      "rollouts",
      "Counterfactual rollouts per divergent possession",
      {"scope", "pair", "rank", "kind", "team", "robot", "t_start", "side", "variant", "rollouts"},
      {},
      std::string(kRolloutNote) + " " + settings};
  for (int i = 0; i < world::kRolloutEndCount; ++i)
    per_side.columns.push_back(world::to_string(static_cast<world::RolloutEnd>(i)));
  per_side.columns.insert(per_side.columns.end(), {"success", "ci_lo", "ci_hi"});
  Table diff{"rollout_differences",
             "Differences of the rollouts' kept share (variant - baseline)",
             {"scope", "pair", "rank", "counted_baseline", "counted_variant", "baseline_success",
              "variant_success", "difference", "ci_lo", "ci_hi"},
             {},
             "Kept share of the possessions counted (rollouts not ending in `timeout`); both "
             "sides share rollout k's seed. Per possession: Newcombe's interval for two "
             "proportions. rank `all`: pooled over the pair's possessions (ratio estimators), "
             "its interval the wider of Newcombe's over all rollouts and the cluster-robust one "
             "with the possessions as the sampled units (the rollouts of one possession share "
             "its start)."};
  Table est{"rollout_estimate",
            "The rollouts' estimate of B - A (docs/compare.md, \"What it estimates\")",
            {"pair",
             "divergent_possessions",
             "rolled_out",
             "not_started",
             "team_possessions",
             "divergent_share",
             "rollouts",
             "timeout_share",
             "horizon_share",
             "kept_baseline",
             "kept_variant",
             "kept_difference",
             "ci_lo",
             "ci_hi",
             "per_team_possession",
             "team_ci_lo",
             "team_ci_hi",
             "pass_baseline",
             "pass_variant",
             "pass_difference",
             "pass_ci_lo",
             "pass_ci_hi",
             "verdict"},
            {},
            "kept_difference: B - A in the share of the team's possessions it keeps, per "
            "divergent possession (the possessions rolled out: all when at most the budget, "
            "else a uniform random sample); per_team_possession: that times divergent_share "
            "(divergent possessions / the team's possessions in the logs, its kicks and the "
            "steals from it), comparable with simulated matches; pass: completed / kicks. "
            "verdict: from the kept interval; `cannot tell` when it holds zero. " +
                settings};
  for (std::size_t v = 1; v < r.variants.size(); ++v) {
    const std::string pair = r.variants[0].name + " vs " + r.variants[v].name;
    std::vector<ClusterCounts> kept, passes;
    std::size_t rolled = 0, not_started = 0;
    std::uint64_t n = 0, timeouts = 0, at_horizon = 0;
    for (const auto& s : rollouts.spans) {
      if (s.variant != v) continue;
      const std::string scope = s.log < r.logs.size() ? r.logs[s.log].log.path : std::string();
      if (s.not_started) {
        ++not_started;
        continue;
      }
      ++rolled;
      add_side(per_side, scope, pair, s, "baseline", r.variants[0].name, s.baseline);
      add_side(per_side, scope, pair, s, "variant", r.variants[v].name, s.variant_ends);
      const ClusterCounts c = kept_counts(s);
      const RatioDifference d = ratio_difference({c});
      diff.rows.push_back({scope, pair, count(s.rank), c.den_b, c.den_v, opt(d.rate_b),
                           opt(d.rate_v), opt(d.diff), d.ci.lo, d.ci.hi});
      kept.push_back(c);
      passes.push_back(pass_counts(s));
      for (const auto* side : {&s.baseline, &s.variant_ends}) {
        n += side->size();
        for (auto e : *side) timeouts += e == world::RolloutEnd::kTimeout;
      }
      for (const auto* f : {&s.baseline_flags, &s.variant_flags})
        for (auto h : f->at_horizon) at_horizon += h;
    }
    const RatioDifference all = ratio_difference(kept);
    diff.rows.push_back({std::string("all possessions"), pair, std::string("all"), all.den_b,
                         all.den_v, opt(all.rate_b), opt(all.rate_v), opt(all.diff), all.ci.lo,
                         all.ci.hi});
    PairSampling smp;
    for (const auto& p : rollouts.sampling)
      if (p.variant == v) smp = p;
    const double share = smp.team_possessions
                             ? std::min(1.0, static_cast<double>(smp.divergent_possessions) /
                                                 static_cast<double>(smp.team_possessions))
                             : 0.0;
    const RatioDifference pass = ratio_difference(passes);
    const double nd = static_cast<double>(n);
    std::string verdict = "no rollouts";
    if (all.diff) {
      verdict = all.ci.lo > 0 ? "B keeps more" : all.ci.hi < 0 ? "B keeps less" : "cannot tell";
    }
    est.rows.push_back({pair,
                        count(smp.divergent_possessions),
                        count(rolled),
                        count(not_started),
                        count(smp.team_possessions),
                        smp.team_possessions ? Cell(share) : Cell(),
                        count(n),
                        n ? Cell(static_cast<double>(timeouts) / nd) : Cell(),
                        n ? Cell(static_cast<double>(at_horizon) / nd) : Cell(),
                        opt(all.rate_b),
                        opt(all.rate_v),
                        opt(all.diff),
                        all.ci.lo,
                        all.ci.hi,
                        all.diff ? Cell(*all.diff * share) : Cell(),
                        all.ci.lo * share,
                        all.ci.hi * share,
                        opt(pass.rate_b),
                        opt(pass.rate_v),
                        opt(pass.diff),
                        pass.ci.lo,
                        pass.ci.hi,
                        verdict});
  }
  return {per_side, diff, est};
}

}  // namespace skillscope::analyzers
