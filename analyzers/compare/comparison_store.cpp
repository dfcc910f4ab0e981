#include "analyzers/compare/comparison_store.h"

#include <ctime>
#include <nlohmann/json.hpp>

#include "analyzers/compare/rollout_store.h"
#include "analyzers/store/run_writer.h"

namespace skillscope::analyzers {
namespace {

// {"K": {"K": n, ...}, ...}: baseline rows, variant columns.
std::string confusion_json(const DecisionComparison& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < kChoiceCount; ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < kChoiceCount; ++k) row[choice_name(k)] = c.confusion[i][k];
    j[choice_name(i)] = row;
  }
  return j.dump();
}

std::optional<std::string> skill_of(const std::optional<VariantDecision>& d) {
  return d ? std::optional<std::string>(skills::skill_name(d->skill)) : std::nullopt;
}
std::optional<std::string> branch_of(const std::optional<VariantDecision>& d) {
  return d ? std::optional<std::string>(skills::sda_branch_reason(d->branch)) : std::nullopt;
}
template <typename F>
auto field(const std::optional<VariantDecision>& d, F f) -> std::optional<decltype(f(*d))> {
  return d ? std::optional(f(*d)) : std::nullopt;
}

Status insert_spans(store::Database& db, std::int64_t comparison_id, const DecisionComparison& c) {
  auto st = db.prepare(
      "INSERT INTO divergences(comparison_id, rank, team, robot, first_frame, last_frame, frames, "
      "start_t_ns, "
      "end_t_ns, baseline_skill, variant_skill, baseline_branch, variant_branch, e_baseline, "
      "e_variant, a_baseline, "
      "a_variant, p_baseline, p_variant, d_rho, d_t) VALUES "
      "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, "
      "?21)");
  if (!st) return st.error();
  std::int64_t rank = 0;
  for (const auto& s : c.spans) {
    const auto& b = s.baseline;
    const auto& v = s.variant;
    const auto& any = b ? b : v;
    st->bind(1, comparison_id).bind(2, ++rank).bind(3, store::team_text(s.team)).bind(4, s.robot);
    st->bind(5, static_cast<std::int64_t>(s.first_frame))
        .bind(6, static_cast<std::int64_t>(s.last_frame));
    st->bind(7, static_cast<std::int64_t>(s.frames)).bind(8, s.start.ns()).bind(9, s.end.ns());
    st->bind(10, skill_of(b).value_or("none")).bind(11, skill_of(v).value_or("none"));
    st->bind(12, branch_of(b)).bind(13, branch_of(v));
    st->bind(14, field(b, [](auto& d) { return d.e; })).bind(15, field(v, [](auto& d) {
                                                               return d.e;
                                                             }));
    st->bind(16, field(b, [](auto& d) { return d.aligned; })).bind(17, field(v, [](auto& d) {
                                                                     return d.aligned;
                                                                   }));
    st->bind(18, field(b, [](auto& d) { return d.threat; })).bind(19, field(v, [](auto& d) {
                                                                    return d.threat;
                                                                  }));
    st->bind(20, field(any, [](auto& d) { return d.d_rho; }));
    st->bind(21, any ? any->d_t : std::nullopt);
    if (Status r = st->run(); !r) return r;
  }
  return Status::Ok();
}

Status insert_all(store::Database& db, const LogComparison& log,
                  const std::vector<Variant>& variants, const std::string& team,
                  const std::string& tool_version, const RolloutReport* rollouts,
                  std::size_t log_index) {
  auto log_id = store::upsert_log(db, log.log);
  if (!log_id) return log_id.error();
  auto drop = db.prepare(
      "DELETE FROM comparisons WHERE log_id = ?1 AND baseline_hash = ?2 AND variant_hash = ?3 AND "
      "team = ?4");
  auto add = db.prepare(
      "INSERT INTO comparisons(log_id, baseline_hash, variant_hash, baseline_name, variant_name, "
      "team, "
      "tool_version, compared_at, baseline_decisions, variant_decisions, carrier_frames, "
      "both_frames, agree_frames, "
      "confusion) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)");
  if (!drop) return drop.error();
  if (!add) return add.error();
  const std::string at = store::now_utc();
  for (std::size_t v = 1; v < variants.size() && v - 1 < log.pairs.size(); ++v) {
    const auto& c = log.pairs[v - 1];
    if (Status s = drop->bind(1, *log_id)
                       .bind(2, variants[0].hash)
                       .bind(3, variants[v].hash)
                       .bind(4, team)
                       .run();
        !s) {
      return s;
    }
    add->bind(1, *log_id)
        .bind(2, variants[0].hash)
        .bind(3, variants[v].hash)
        .bind(4, variants[0].name);
    add->bind(5, variants[v].name).bind(6, team).bind(7, tool_version).bind(8, at);
    add->bind(9, static_cast<std::int64_t>(log.decisions[0]))
        .bind(10, static_cast<std::int64_t>(log.decisions[v]));
    add->bind(11, static_cast<std::int64_t>(c.carrier_frames))
        .bind(12, static_cast<std::int64_t>(c.both_frames));
    add->bind(13, static_cast<std::int64_t>(c.agree_frames)).bind(14, confusion_json(c));
    if (Status s = add->run(); !s) return s;
    const std::int64_t comparison_id = db.last_insert_id();
    if (Status s = insert_spans(db, comparison_id, c); !s) return s;
    if (!rollouts) continue;
    std::vector<const SpanRollouts*> mine;
    for (const auto& r : rollouts->spans) {
      if (r.log == log_index && r.variant == v) mine.push_back(&r);
    }
    if (Status s = insert_rollouts(db, comparison_id, mine, rollouts->settings, variants[0].hash,
                                   variants[v].hash);
        !s) {
      return s;
    }
  }
  return Status::Ok();
}

constexpr const char* kStoredSql =
    "SELECT l.path, c.baseline_name, c.variant_name, c.team, c.baseline_hash, c.variant_hash, "
    "c.carrier_frames, "
    "c.agree_frames, (SELECT COUNT(*) FROM divergences d WHERE d.comparison_id = c.id), "
    "(SELECT MAX(d.end_t_ns - d.start_t_ns) FROM divergences d WHERE d.comparison_id = c.id) "
    "FROM comparisons c JOIN logs l ON l.id = c.log_id WHERE (?1 IS NULL OR l.path GLOB ?1) ORDER "
    "BY l.path, c.id";

}  // namespace

Result<report::Table> stored_comparisons(store::Database& db,
                                         const std::optional<std::string>& log_glob) {
  report::Table t{
      "comparisons",
      "Stored variant comparisons",
      {"log", "baseline", "variant", "team", "baseline_config", "variant_config", "carrier_frames",
       "agreement", "divergent_spans", "longest_span_s"},
      {},
      "From `skillscope compare --db`; agreement over frames where either variant decided."};
  if (!db.has_table("comparisons")) return t;
  auto q = db.prepare(kStoredSql);
  if (!q) return q.error();
  q->bind(1, log_glob);
  for (;;) {
    auto row = q->step();
    if (!row) return row.error();
    if (!row.value()) break;
    const std::int64_t frames = q->int64(6), agree = q->int64(7);
    t.rows.push_back(
        {q->text(0), q->text(1), q->text(2), q->text(3), q->text(4), q->text(5), frames,
         frames ? report::Cell(static_cast<double>(agree) / static_cast<double>(frames))
                : report::Cell(1.0),
         q->int64(8),
         q->is_null(9) ? report::Cell() : report::Cell(static_cast<double>(q->int64(9)) * 1e-9)});
  }
  return t;
}

Status write_comparisons(store::Database& db, const LogComparison& log,
                         const std::vector<Variant>& variants, const std::string& team,
                         const std::string& tool_version, const RolloutReport* rollouts,
                         std::size_t log_index) {
  return db.write_transaction(
      [&] { return insert_all(db, log, variants, team, tool_version, rollouts, log_index); });
}

}  // namespace skillscope::analyzers
