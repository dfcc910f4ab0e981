#include "analyzers/compare/compare_report.h"

#include <cstdio>

#include "core/skills/skill.h"

namespace skillscope::analyzers {
namespace {

using report::Cell;
using report::Table;

Cell count(std::uint64_t n) { return static_cast<std::int64_t>(n); }
Cell opt(const std::optional<double>& v) { return v ? Cell(*v) : Cell(); }
Cell yes_no(bool b) { return std::string(b ? "yes" : "no"); }

constexpr const char* kEstimateNote =
    "Observational estimate: the success rate (ended in a kick, as Table 1) of the logged episodes "
    "whose observed "
    "skill matched the variant's choice at the episode's start, with 95% Wilson intervals. An "
    "association in the "
    "logged play, not a causal effect of playing the variant.";

Table summary(const ComparisonReport& r, const std::string& scope,
              const std::vector<DecisionComparison>& pairs,
              const std::vector<std::uint64_t>* decisions) {
  Table t{"summary",
          "Variants against the baseline",
          {"scope", "variant", "config", "decisions", "carrier_frames", "both_frames",
           "agree_frames", "agreement", "divergent_spans", "restricted_frames", "command_frames"},
          {},
          "The first variant is the baseline; agreement is over frames where either side decided; "
          "restricted_frames: "
          "frames where a config rule (kick_only, dribble_offensive_half_only) replaced Algorithm "
          "1's skill; command_frames: frames of the same skill whose commands differ beyond the "
          "tolerance (with --commands; divergent too)."};
  for (std::size_t v = 0; v < r.variants.size(); ++v) {
    std::vector<Cell> row{scope, r.variants[v].name, r.variants[v].hash,
                          decisions ? count((*decisions)[v]) : Cell()};
    if (v == 0) {
      const std::uint64_t restricted = pairs.empty() ? 0 : pairs.front().baseline_restricted;
      row.insert(row.end(), {Cell(), Cell(), Cell(), Cell(), Cell(), count(restricted), Cell()});
    } else {
      const auto& c = pairs[v - 1];
      row.insert(row.end(), {count(c.carrier_frames), count(c.both_frames), count(c.agree_frames),
                             c.agreement(), count(c.spans.size()), count(c.variant_restricted),
                             count(c.command_frames)});
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table confusion(const ComparisonReport& r, const std::string& scope,
                const std::vector<DecisionComparison>& pairs) {
  Table t{"confusion",
          "Chosen skills, baseline rows against variant columns",
          {"scope", "variant", "baseline"},
          {},
          "none: that side made no decision on the frame."};
  for (std::size_t j = 0; j < kChoiceCount; ++j) t.columns.push_back(choice_name(j));
  for (std::size_t v = 1; v < r.variants.size(); ++v) {
    for (std::size_t i = 0; i < kChoiceCount; ++i) {
      std::vector<Cell> row{scope, r.variants[v].name, std::string(choice_name(i))};
      for (std::size_t j = 0; j < kChoiceCount; ++j)
        row.push_back(count(pairs[v - 1].confusion[i][j]));
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

Table branches(const ComparisonReport& r, const std::string& scope,
               const std::vector<DecisionComparison>& pairs) {
  Table t{"branches",
          "Algorithm 1 branches that changed",
          {"scope", "variant", "baseline_branch", "variant_branch", "frames"},
          {},
          "Frames where both decided and Algorithm 1 took another branch (E <= delta, A, P)."};
  for (std::size_t v = 1; v < r.variants.size(); ++v) {
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j) {
        const auto n = pairs[v - 1].branches[i][j];
        if (i == j || n == 0) continue;
        t.rows.push_back({scope, r.variants[v].name,
                          std::string(skills::sda_branch_reason(static_cast<skills::SdaBranch>(i))),
                          std::string(skills::sda_branch_reason(static_cast<skills::SdaBranch>(j))),
                          count(n)});
      }
    }
  }
  return t;
}

void span_side(std::vector<Cell>& row, const std::optional<VariantDecision>& d) {
  if (!d) {
    row.insert(row.end(), {std::string("none"), Cell(), Cell(), Cell(), Cell(), Cell()});
    return;
  }
  row.insert(row.end(), {std::string(skills::skill_name(d->skill)), d->e, yes_no(d->aligned),
                         yes_no(d->threat), d->d_rho, opt(d->d_t)});
}

Table spans(const ComparisonReport& r, const std::string& scope,
            const std::vector<DecisionComparison>& pairs, std::size_t max_spans) {
  Table t{"spans",
          "Divergent spans, longest first",
          {"scope",      "variant",    "rank",           "team",           "robot",
           "t_start",    "t_end",      "frames",         "baseline_skill", "baseline_e",
           "baseline_a", "baseline_p", "baseline_d_rho", "baseline_d_t",   "variant_skill",
           "variant_e",  "variant_a",  "variant_p",      "variant_d_rho",  "variant_d_t",
           "kind"},
          {},
          "Times in s after the log's first frame; E, A, P, d_rho, d_T on the span's first frame; "
          "kind: choice (the skills differ) or command (the same skill, commands beyond the "
          "tolerance)."};
  for (std::size_t v = 1; v < r.variants.size(); ++v) {
    const auto& all = pairs[v - 1].spans;
    for (std::size_t k = 0; k < all.size() && k < max_spans; ++k) {
      const auto& s = all[k];
      std::vector<Cell> row{
          scope,          r.variants[v].name, count(k + 1), std::string(world::team_name(s.team)),
          count(s.robot), s.t_start,          s.t_end,      count(s.frames)};
      span_side(row, s.baseline);
      span_side(row, s.variant);
      row.push_back(std::string(s.command ? "command" : "choice"));
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

Table episodes(const ComparisonReport& r) {
  Table t{"episodes",
          "Episodes with each variant's choice at their start",
          {"team", "robot", "t_ns", "observed", "success", "threat"},
          {},
          ""};
  for (const auto& v : r.variants) t.columns.push_back(v.name);
  for (const auto& ep : r.episodes) {
    std::vector<Cell> row{std::string(world::team_name(ep.robot.team)),
                          count(ep.robot.id),
                          Cell(ep.start.ns()),
                          std::string(to_string(ep.observed)),
                          yes_no(ep.success),
                          ep.threat ? yes_no(*ep.threat) : Cell()};
    for (const auto& c : ep.choices)
      row.push_back(std::string(c ? skills::skill_name(*c) : "none"));
    t.rows.push_back(std::move(row));
  }
  return t;
}

Table estimate(const ComparisonReport& r) {
  Table t{"estimate",
          "Observational estimate over all logs",
          {"variant", "threat", "episodes", "matched", "successes", "rate", "ci_lo", "ci_hi"},
          {},
          kEstimateNote};
  for (std::size_t v = 0; v < r.variants.size() && v < r.estimates.size(); ++v) {
    for (std::size_t s = 0; s < kThreatSplits; ++s) {
      const auto& c = r.estimates[v].cells[s];
      t.rows.push_back({r.variants[v].name,
                        std::string(threat_split_name(static_cast<ThreatSplit>(s))),
                        count(r.estimates[v].episodes), count(c.matched), count(c.successes),
                        c.matched ? Cell(c.rate()) : Cell(), c.ci.lo, c.ci.hi});
    }
  }
  return t;
}

// Tables of one name across scopes become one table.
void append(std::vector<Table>& out, Table t) {
  for (auto& o : out) {
    if (o.name == t.name) {
      o.rows.insert(o.rows.end(), std::make_move_iterator(t.rows.begin()),
                    std::make_move_iterator(t.rows.end()));
      return;
    }
  }
  out.push_back(std::move(t));
}

}  // namespace

ComparisonReport make_report(std::vector<Variant> variants, std::vector<LogComparison> logs) {
  ComparisonReport r;
  r.variants = std::move(variants);
  r.logs = std::move(logs);
  r.pooled.resize(r.variants.empty() ? 0 : r.variants.size() - 1);
  for (const auto& l : r.logs) {
    for (std::size_t i = 0; i < r.pooled.size() && i < l.pairs.size(); ++i)
      r.pooled[i].add(l.pairs[i]);
    r.episodes.insert(r.episodes.end(), l.episodes.begin(), l.episodes.end());
  }
  r.estimates = observational_estimate(r.episodes, r.variants.size());
  return r;
}

std::vector<report::Table> report_tables(const ComparisonReport& r, const ReportOptions& options) {
  std::vector<Table> out;
  auto scope = [&](const std::string& name, const std::vector<DecisionComparison>& pairs,
                   const std::vector<std::uint64_t>* decisions) {
    append(out, summary(r, name, pairs, decisions));
    append(out, confusion(r, name, pairs));
    append(out, branches(r, name, pairs));
    append(out, spans(r, name, pairs, options.max_spans));
  };
  for (const auto& l : r.logs) scope(l.log.path, l.pairs, &l.decisions);
  if (r.logs.size() != 1) scope("all logs", r.pooled, nullptr);
  if (options.episodes) out.push_back(episodes(r));
  out.push_back(estimate(r));
  return out;
}

Table verdict_table(const ComparisonReport& r) {
  Table t{"verdict",
          "Verdict against the baseline (observational estimate, 95% intervals)",
          {"variant", "threat", "baseline rate", "baseline ci", "variant rate", "variant ci",
           "verdict"},
          {},
          kEstimateNote};
  if (r.estimates.empty()) return t;
  auto ci = [](const EstimateCell& c) {
    char b[64];
    std::snprintf(b, sizeof b, "[%.3f, %.3f]", c.ci.lo, c.ci.hi);
    return std::string(b);
  };
  for (std::size_t v = 1; v < r.variants.size() && v < r.estimates.size(); ++v) {
    for (std::size_t s = 0; s < kThreatSplits; ++s) {
      const EstimateCell& b = r.estimates[0].cells[s];
      const EstimateCell& c = r.estimates[v].cells[s];
      std::string verdict = "no clear difference";
      if (b.matched == 0 || c.matched == 0)
        verdict = "not enough episodes";
      else if (c.ci.lo > b.ci.hi)
        verdict = "higher";
      else if (c.ci.hi < b.ci.lo)
        verdict = "lower";
      t.rows.push_back({r.variants[v].name,
                        std::string(threat_split_name(static_cast<ThreatSplit>(s))),
                        b.matched ? Cell(b.rate()) : Cell(), ci(b),
                        c.matched ? Cell(c.rate()) : Cell(), ci(c), verdict});
    }
  }
  return t;
}

}  // namespace skillscope::analyzers
