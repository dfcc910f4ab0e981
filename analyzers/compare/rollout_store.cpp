#include "analyzers/compare/rollout_store.h"

#include "analyzers/store/run_writer.h"

namespace skillscope::analyzers {
namespace {

std::int64_t i64(std::uint64_t n) { return static_cast<std::int64_t>(n); }

constexpr const char* kStoredSql =
    "SELECT l.path, c.baseline_name, c.variant_name, r.span_rank, r.side, r.team, r.robot, "
    "r.start_t_ns, r.rollouts, r.completed, r.kept, r.lost, r.out_of_field, r.timeouts, "
    "r.success_rate, r.ci_lo, r.ci_hi, r.difference, r.diff_lo, r.diff_hi FROM rollouts r JOIN "
    "comparisons c ON c.id = r.comparison_id JOIN logs l ON l.id = c.log_id WHERE (?1 IS NULL OR "
    "l.path GLOB ?1) ORDER BY l.path, c.id, r.span_rank, r.side";

}  // namespace

Status insert_rollouts(store::Database& db, std::int64_t comparison_id,
                       const std::vector<const SpanRollouts*>& spans,
                       const RolloutSettings& settings, const std::string& baseline_hash,
                       const std::string& variant_hash) {
  auto st = db.prepare(
      "INSERT INTO rollouts(comparison_id, span_rank, side, config_hash, team, robot, start_t_ns, "
      "rollouts, completed, kept, lost, out_of_field, timeouts, success_rate, ci_lo, ci_hi, "
      "difference, diff_lo, diff_hi, horizon_s, opponent, pressers, seed) VALUES (?1, ?2, ?3, ?4, "
      "?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23)");
  if (!st) return st.error();
  for (const SpanRollouts* s : spans) {
    const PairedDifference d = paired_difference(paired_counts(s->baseline, s->variant_ends));
    for (int side = 0; side < 2; ++side) {
      const RolloutTally t = tally(side == 0 ? s->baseline : s->variant_ends);
      const Interval ci = t.ci();
      st->bind(1, comparison_id)
          .bind(2, i64(s->log_rank))
          .bind(3, std::string(side == 0 ? "baseline" : "variant"))
          .bind(4, side == 0 ? baseline_hash : variant_hash);
      st->bind(5, store::team_text(s->span.team))
          .bind(6, s->span.robot)
          .bind(7, s->span.start.ns())
          .bind(8, i64(t.n()));
      for (int e = 0; e < world::kRolloutEndCount; ++e) st->bind(9 + e, i64(t.ends[e]));
      st->bind(14, t.n() ? std::optional<double>(t.rate()) : std::nullopt)
          .bind(15, ci.lo)
          .bind(16, ci.hi);
      st->bind(17, d.n ? std::optional<double>(d.diff) : std::nullopt)
          .bind(18, d.ci.lo)
          .bind(19, d.ci.hi);
      st->bind(20, settings.horizon)
          .bind(21, settings.opponent)
          .bind(22, static_cast<std::int64_t>(settings.pressers))
          .bind(23, static_cast<std::int64_t>(settings.seed));
      if (Status r = st->run(); !r) return r;
    }
  }
  return Status::Ok();
}

Result<report::Table> stored_rollouts(store::Database& db,
                                      const std::optional<std::string>& log_glob) {
  report::Table t{"rollouts",
                  "Stored counterfactual rollouts",
                  {"log",     "baseline", "variant",   "span_rank",  "side",    "team",   "robot",
                   "t_ns",    "rollouts", "completed", "kept",       "lost",    "out",    "timeout",
                   "success", "ci_lo",    "ci_hi",     "difference", "diff_lo", "diff_hi"},
                  {},
                  "From `skillscope compare --rollouts K --db`; difference: variant - baseline, "
                  "paired by seed."};
  if (!db.has_table("rollouts")) return t;
  auto q = db.prepare(kStoredSql);
  if (!q) return q.error();
  q->bind(1, log_glob);
  for (;;) {
    auto row = q->step();
    if (!row) return row.error();
    if (!row.value()) break;
    std::vector<report::Cell> cells;
    for (int c = 0; c < 20; ++c) {
      if (q->is_null(c)) {
        cells.emplace_back();
      } else if (c <= 2 || c == 4 || c == 5) {
        cells.emplace_back(q->text(c));
      } else if (c >= 14) {
        cells.emplace_back(q->real(c));
      } else {
        cells.emplace_back(q->int64(c));
      }
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

}  // namespace skillscope::analyzers
