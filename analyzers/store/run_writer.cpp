#include "analyzers/store/run_writer.h"

#include <ctime>
#include <map>

namespace skillscope::analyzers::store {

const char* team_text(world::TeamColor t) { return world::team_name(t); }

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

namespace {

std::optional<std::string> team_opt(const std::optional<world::TeamColor>& t) {
  return t ? std::optional<std::string>(team_text(*t)) : std::nullopt;
}

// A pass finds its kick's row by the kick's key (events.h); an episode its pass's row by
// the pass's index in AnalysisResult::passes.
using KickIds = std::map<KickKey, std::int64_t>;
using PassIds = std::vector<std::int64_t>;

// Prepares `sql` and runs `bind_and_run(statement, row)` for every row, stopping at the
// first error.
template <typename Rows, typename Fn>
Status insert_rows(Database& db, const char* sql, const Rows& rows, Fn bind_and_run) {
  auto st = db.prepare(sql);
  if (!st) return st.error();
  for (const auto& row : rows) {
    if (Status s = bind_and_run(st.value(), row); !s) return s;
  }
  return Status::Ok();
}

// Replaces the run of this log and configuration; returns the new run's id.
Result<std::int64_t> replace_run(Database& db, std::int64_t log_id, const RunRecord& run,
                                 const AnalysisResult& r) {
  auto drop = db.prepare("DELETE FROM runs WHERE log_id = ?1 AND config_hash = ?2");
  if (!drop) return drop.error();
  if (Status s = drop->bind(1, log_id).bind(2, run.config_hash).run(); !s) return s.error();
  auto add = db.prepare(
      "INSERT INTO runs(log_id, config_hash, tool_version, analysed_at, frames, running_s, "
      "yellow_possession_s, blue_possession_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  if (!add) return add.error();
  if (Status s = add->bind(1, log_id)
                     .bind(2, run.config_hash)
                     .bind(3, run.tool_version)
                     .bind(4, now_utc())
                     .bind(5, static_cast<std::int64_t>(r.frames))
                     .bind(6, r.running_s)
                     .bind(7, r.yellow_possession_s)
                     .bind(8, r.blue_possession_s)
                     .run();
      !s) {
    return s.error();
  }
  return db.last_insert_id();
}

Status insert_kicks(Database& db, std::int64_t run_id, const std::vector<KickEvent>& kicks,
                    KickIds& kick_ids) {
  return insert_rows(
      db,
      "INSERT INTO kicks(run_id, t_ns, team, robot, x, y, speed, direction, chip, set_piece) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)",
      kicks, [&](Statement& st, const KickEvent& k) {
        Status s = st.bind(1, run_id)
                       .bind(2, k.time.ns())
                       .bind(3, team_text(k.kicker.team))
                       .bind(4, k.kicker.id)
                       .bind(5, k.position.x())
                       .bind(6, k.position.y())
                       .bind(7, k.speed)
                       .bind(8, k.direction)
                       .bind(9, k.chip)
                       .bind(10, k.set_piece)
                       .run();
        if (s) kick_ids[kick_key(k)] = db.last_insert_id();
        return s;
      });
}

Status insert_passes(Database& db, std::int64_t run_id, const std::vector<PassEvent>& passes,
                     const KickIds& kick_ids, PassIds& pass_ids) {
  return insert_rows(
      db,
      "INSERT INTO passes(run_id, kick_id, team, robot, t_ns, shot, outcome, receiver_team, "
      "receiver_robot, "
      "end_t_ns, end_x, end_y, length, goal_confirmed) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, "
      "?10, ?11, ?12, ?13, ?14)",
      passes, [&](Statement& st, const PassEvent& p) {
        auto kid = kick_ids.find(kick_key(p.kick));
        st.bind(1, run_id);
        if (kid != kick_ids.end()) st.bind(2, kid->second);
        Status s =
            st.bind(3, team_text(p.kick.kicker.team))
                .bind(4, p.kick.kicker.id)
                .bind(5, p.kick.time.ns())
                .bind(6, p.shot)
                .bind(7, to_string(p.outcome))
                .bind(8, team_opt(p.receiver ? std::optional(p.receiver->team) : std::nullopt))
                .bind(9, p.receiver ? std::optional<std::uint32_t>(p.receiver->id) : std::nullopt)
                .bind(10, p.end_time.ns())
                .bind(11, p.end_position.x())
                .bind(12, p.end_position.y())
                .bind(13, p.length)
                .bind(14, p.goal_confirmed)
                .run();
        if (s) pass_ids.push_back(db.last_insert_id());
        return s;
      });
}

Status insert_possession_changes(Database& db, std::int64_t run_id,
                                 const std::vector<PossessionChange>& changes) {
  return insert_rows(db,
                     "INSERT INTO possession_changes(run_id, t_ns, from_team, to_team, robot) "
                     "VALUES (?1, ?2, ?3, ?4, ?5)",
                     changes, [&](Statement& st, const PossessionChange& c) {
                       return st.bind(1, run_id)
                           .bind(2, c.time.ns())
                           .bind(3, team_opt(c.from))
                           .bind(4, team_opt(c.to))
                           .bind(5,
                                 c.robot ? std::optional<std::uint32_t>(c.robot->id) : std::nullopt)
                           .run();
                     });
}

Status insert_steals(Database& db, std::int64_t run_id, const std::vector<StealEvent>& steals) {
  return insert_rows(
      db, "INSERT INTO steals(run_id, t_ns, team, robot, from_team) VALUES (?1, ?2, ?3, ?4, ?5)",
      steals, [&](Statement& st, const StealEvent& s) {
        return st.bind(1, run_id)
            .bind(2, s.time.ns())
            .bind(3, team_text(s.by.team))
            .bind(4, s.by.id)
            .bind(5, team_text(s.from))
            .run();
      });
}

Status insert_threats(Database& db, std::int64_t run_id,
                      const std::vector<ThreatEpisode>& threats) {
  return insert_rows(db,
                     "INSERT INTO threats(run_id, team, robot, start_t_ns, end_t_ns, min_d_t) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
                     threats, [&](Statement& st, const ThreatEpisode& t) {
                       return st.bind(1, run_id)
                           .bind(2, team_text(t.carrier.team))
                           .bind(3, t.carrier.id)
                           .bind(4, t.start.ns())
                           .bind(5, t.end.ns())
                           .bind(6, t.min_d_t)
                           .run();
                     });
}

Status insert_episodes(Database& db, std::int64_t run_id,
                       const std::vector<PossessionEpisode>& episodes, const PassIds& pass_ids) {
  return insert_rows(
      db,
      "INSERT INTO episodes(run_id, team, robot, start_t_ns, end_t_ns, end_reason, observed_skill, "
      "contact_fraction, ball_displacement, heading_change, orbit_angle, set_piece, "
      "threat_at_start, "
      "sda_skill, e_at_start, d_rho, d_t, pass_id, sda_skill_planner, e_planner, "
      "sda_skill_hindsight, e_hindsight, confidence) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, "
      "?19, ?20, ?21, ?22, ?23)",
      episodes, [&](Statement& st, const PossessionEpisode& e) {
        st.bind(1, run_id)
            .bind(2, team_text(e.robot.team))
            .bind(3, e.robot.id)
            .bind(4, e.start.ns())
            .bind(5, e.end.ns())
            .bind(6, to_string(e.end_reason))
            .bind(7, to_string(e.observed))
            .bind(8, e.contact_fraction)
            .bind(9, e.ball_displacement)
            .bind(10, e.heading_change)
            .bind(11, e.orbit_angle)
            .bind(12, e.set_piece)
            .bind(13, e.threat_at_start)
            .bind(14, e.sda_skill)
            .bind(15, e.e_at_start)
            .bind(16, e.d_rho_at_start)
            .bind(17, e.d_t_at_start)
            .bind(19, e.sda_skill_planner)
            .bind(20, e.e_planner)
            .bind(21, e.sda_skill_hindsight)
            .bind(22, e.e_hindsight)
            .bind(23, e.confidence);
        if (e.pass_index && *e.pass_index < pass_ids.size()) st.bind(18, pass_ids[*e.pass_index]);
        return st.run();
      });
}

Status insert_frame_decisions(Database& db, std::int64_t run_id,
                              const std::vector<FrameDecisionRow>& frames) {
  return insert_rows(db,
                     "INSERT INTO frame_decisions(run_id, t_ns, team, robot, skill, e, a, p, "
                     "d_rho, d_t, target_x, target_y) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)",
                     frames, [&](Statement& st, const FrameDecisionRow& f) {
                       return st.bind(1, run_id)
                           .bind(2, f.time.ns())
                           .bind(3, team_text(f.robot.team))
                           .bind(4, f.robot.id)
                           .bind(5, f.skill)
                           .bind(6, f.e)
                           .bind(7, f.aligned)
                           .bind(8, f.threat)
                           .bind(9, f.d_rho)
                           .bind(10, f.d_t)
                           .bind(11, f.target.x())
                           .bind(12, f.target.y())
                           .run();
                     });
}

// Inserts everything of a run, one table after another; the caller owns the transaction.
Result<std::int64_t> insert_run(Database& db, const LogRecord& log, const RunRecord& run,
                                const AnalysisResult& r, const std::vector<ThreatEpisode>& threats,
                                const std::vector<FrameDecisionRow>& frames) {
  auto log_id = upsert_log(db, log);
  if (!log_id) return log_id.error();
  auto run_id = replace_run(db, *log_id, run, r);
  if (!run_id) return run_id.error();
  const std::int64_t id = *run_id;
  KickIds kick_ids;
  PassIds pass_ids;
  if (Status s = insert_kicks(db, id, r.kicks, kick_ids); !s) return s.error();
  if (Status s = insert_passes(db, id, r.passes, kick_ids, pass_ids); !s) return s.error();
  if (Status s = insert_possession_changes(db, id, r.possession_changes); !s) return s.error();
  if (Status s = insert_steals(db, id, r.steals); !s) return s.error();
  if (Status s = insert_threats(db, id, threats); !s) return s.error();
  if (Status s = insert_episodes(db, id, r.episodes, pass_ids); !s) return s.error();
  if (Status s = insert_frame_decisions(db, id, frames); !s) return s.error();
  return run_id;
}

}  // namespace

Result<std::int64_t> upsert_log(Database& db, const LogRecord& log) {
  auto upsert = db.prepare(
      "INSERT INTO logs(path, content_hash, yellow_team, blue_team, duration_s) VALUES (?1, ?2, "
      "?3, ?4, ?5) "
      "ON CONFLICT(content_hash) DO UPDATE SET path = ?1, yellow_team = ?3, blue_team = ?4, "
      "duration_s = ?5");
  if (!upsert) return upsert.error();
  if (Status s = upsert->bind(1, log.path)
                     .bind(2, log.content_hash)
                     .bind(3, log.yellow_team)
                     .bind(4, log.blue_team)
                     .bind(5, log.duration_s)
                     .run();
      !s) {
    return s.error();
  }
  auto find = db.prepare("SELECT id FROM logs WHERE content_hash = ?1");
  if (!find) return find.error();
  find->bind(1, log.content_hash);
  auto found = find->step();
  if (!found) return found.error();
  const std::int64_t log_id = find->int64(0);
  find->reset();
  return log_id;
}

Result<std::int64_t> write_run(Database& db, const LogRecord& log, const RunRecord& run,
                               const AnalysisResult& result,
                               const std::vector<ThreatEpisode>& threats,
                               const std::vector<FrameDecisionRow>& frames) {
  // Other runs may hold the write lock: the store's one write path waits for them.
  std::int64_t id = 0;
  Status s = db.write_transaction([&]() -> Status {
    auto r = insert_run(db, log, run, result, threats, frames);
    if (!r) return r.error();
    id = *r;
    return Status::Ok();
  });
  if (!s) return s.error();
  return id;
}

}  // namespace skillscope::analyzers::store
