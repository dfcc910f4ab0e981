#include "analyzers/store/run_reader.h"

#include "analyzers/store/content_hash.h"

#include <initializer_list>
#include <map>
#include <string_view>

namespace skillscope::analyzers::store {
namespace {

Error bad_value(const Database& db, const char* table, std::int64_t id, const std::string& value) {
  return Error{
      db.path(), std::nullopt,
      std::string(table) + " row " + std::to_string(id) + ": unknown value '" + value + "'"};
}

template <typename E>
std::optional<E> parse(const std::string& text, std::initializer_list<E> values) {
  for (E v : values) {
    if (text == to_string(v)) return v;
  }
  return std::nullopt;
}

std::optional<world::TeamColor> parse_team(const std::string& text) {
  if (text == world::team_name(world::TeamColor::kYellow)) return world::TeamColor::kYellow;
  if (text == world::team_name(world::TeamColor::kBlue)) return world::TeamColor::kBlue;
  return std::nullopt;
}

// Reads every row of `sql` (run id bound to ?1) through `row`, which may fail.
template <typename F>
Status each_row(Database& db, const std::string& sql, std::int64_t run_id, F row) {
  auto st = db.prepare(sql);
  if (!st) return st.error();
  st->bind(1, run_id);
  while (true) {
    auto more = st->step();
    if (!more) return more.error();
    if (!*more) return Status{};
    if (Status s = row(*st); !s) return s;
  }
}

Timestamp ns(const Statement& s, int col) { return Timestamp::from_ns(s.int64(col)); }
std::optional<std::string> opt_text(const Statement& s, int col) {
  return s.is_null(col) ? std::nullopt : std::optional<std::string>(s.text(col));
}
std::optional<double> opt_real(const Statement& s, int col) {
  return s.is_null(col) ? std::nullopt : std::optional<double>(s.real(col));
}

}  // namespace

Result<std::optional<StoredRun>> read_run(Database& db, const std::string& content_hash,
                                          const std::optional<std::string>& config_hash) {
  auto find = db.prepare(
      "SELECT runs.id FROM runs JOIN logs ON logs.id = runs.log_id WHERE logs.content_hash = ?1 "
      "AND (?2 IS NULL OR runs.config_hash = ?2) ORDER BY runs.id DESC LIMIT 1");
  if (!find) return find.error();
  find->bind(1, content_hash).bind(2, config_hash);
  auto found = find->step();
  if (!found) return found.error();
  if (!*found) return std::optional<StoredRun>{};
  auto run = read_run_by_id(db, find->int64(0));
  if (!run) return run.error();
  return std::optional<StoredRun>(std::move(*run));
}

Result<StoredRun> read_run_by_id(Database& db, std::int64_t run_id) {
  auto find = db.prepare(
      "SELECT id, config_hash, frames, running_s, yellow_possession_s, blue_possession_s FROM "
      "runs WHERE id = ?1");
  if (!find) return find.error();
  find->bind(1, run_id);
  auto found = find->step();
  if (!found) return found.error();
  if (!*found)
    return Error{db.path(), std::nullopt,
                 "no run " + std::to_string(run_id) + " in the runs table"};
  StoredRun run;
  run.run_id = find->int64(0);
  std::map<std::int64_t, std::size_t> pass_index;  // passes.id -> index in result.passes
  run.config_hash = find->text(1);
  AnalysisResult& r = run.result;
  r.frames = static_cast<std::uint64_t>(find->int64(2));
  r.running_s = find->real(3);
  r.yellow_possession_s = find->real(4);
  r.blue_possession_s = find->real(5);

  auto robot = [&](const Statement& s, int team_col, int id_col,
                   const char* table) -> Result<RobotRef> {
    const auto team = parse_team(s.text(team_col));
    if (!team) return bad_value(db, table, s.int64(0), s.text(team_col));
    return RobotRef{*team, static_cast<std::uint32_t>(s.int64(id_col))};
  };
  auto kick_of = [&](const Statement& s, const char* table) -> Result<KickEvent> {
    KickEvent k;
    auto who = robot(s, 1, 2, table);
    if (!who) return who.error();
    k.kicker = *who;
    k.time = ns(s, 3);
    k.position = {s.real(4), s.real(5)};
    k.speed = s.real(6);
    k.direction = s.real(7);
    k.chip = s.int64(8) != 0;
    k.set_piece = s.int64(9) != 0;
    return k;
  };
  if (Status done = each_row(db,
                             "SELECT id, team, robot, t_ns, x, y, speed, direction, chip, "
                             "set_piece FROM kicks WHERE run_id = ?1 "
                             "ORDER BY t_ns, id",
                             run.run_id,
                             [&](const Statement& s) -> Status {
                               auto k = kick_of(s, "kicks");
                               if (!k) return k.error();
                               r.kicks.push_back(*k);
                               return {};
                             });
      !done) {
    return done.error();
  }
  if (Status done = each_row(db,
                             "SELECT passes.id, passes.team, passes.robot, passes.t_ns, kicks.x, "
                             "kicks.y, kicks.speed, kicks.direction, "
                             "kicks.chip, kicks.set_piece, passes.shot, passes.outcome, "
                             "passes.receiver_team, passes.receiver_robot, "
                             "passes.end_t_ns, passes.end_x, passes.end_y, passes.length, "
                             "passes.goal_confirmed FROM passes "
                             "LEFT JOIN kicks ON kicks.id = passes.kick_id WHERE passes.run_id = "
                             "?1 ORDER BY passes.t_ns, passes.id",
                             run.run_id,
                             [&](const Statement& s) -> Status {
                               PassEvent p;
                               auto k = kick_of(s, "passes");
                               if (!k) return k.error();
                               p.kick = *k;
                               p.shot = s.int64(10) != 0;
                               const auto outcome =
                                   parse(s.text(11),
                                         {PassOutcome::kCompleted, PassOutcome::kIntercepted,
                                          PassOutcome::kOutTouchLine, PassOutcome::kOutGoalLine,
                                          PassOutcome::kGoal, PassOutcome::kShotMissed,
                                          PassOutcome::kOther, PassOutcome::kOwnGoal});
                               if (!outcome) return bad_value(db, "passes", s.int64(0), s.text(11));
                               p.outcome = *outcome;
                               if (!s.is_null(12)) {
                                 auto rec = robot(s, 12, 13, "passes");
                                 if (!rec) return rec.error();
                                 p.receiver = *rec;
                               }
                               p.end_time = ns(s, 14);
                               p.end_position = {s.real(15), s.real(16)};
                               p.length = s.real(17);
                               p.goal_confirmed = s.int64(18) != 0;
                               pass_index[s.int64(0)] = r.passes.size();
                               r.passes.push_back(p);
                               return {};
                             });
      !done) {
    return done.error();
  }
  if (Status done = each_row(db,
                             "SELECT id, t_ns, from_team, to_team, robot FROM possession_changes "
                             "WHERE run_id = ?1 ORDER BY t_ns, id",
                             run.run_id,
                             [&](const Statement& s) -> Status {
                               PossessionChange c;
                               c.time = ns(s, 1);
                               if (!s.is_null(2)) c.from = parse_team(s.text(2));
                               if (!s.is_null(3)) c.to = parse_team(s.text(3));
                               if ((!s.is_null(2) && !c.from) || (!s.is_null(3) && !c.to)) {
                                 return bad_value(db, "possession_changes", s.int64(0),
                                                  s.text(c.from ? 3 : 2));
                               }
                               if (!s.is_null(4) && c.to)
                                 c.robot = RobotRef{*c.to, static_cast<std::uint32_t>(s.int64(4))};
                               r.possession_changes.push_back(c);
                               return {};
                             });
      !done) {
    return done.error();
  }
  if (Status done = each_row(
          db,
          "SELECT id, t_ns, team, robot, from_team FROM steals WHERE run_id = ?1 ORDER BY t_ns, id",
          run.run_id,
          [&](const Statement& s) -> Status {
            StealEvent e;
            e.time = ns(s, 1);
            auto by = robot(s, 2, 3, "steals");
            const auto from = parse_team(s.text(4));
            if (!by) return by.error();
            if (!from) return bad_value(db, "steals", s.int64(0), s.text(4));
            e.by = *by;
            e.from = *from;
            r.steals.push_back(e);
            return {};
          });
      !done) {
    return done.error();
  }
  if (Status done = each_row(
          db,
          "SELECT id, team, robot, start_t_ns, end_t_ns, min_d_t FROM threats WHERE run_id = ?1 "
          "ORDER BY start_t_ns, id",
          run.run_id,
          [&](const Statement& s) -> Status {
            ThreatEpisode t;
            auto who = robot(s, 1, 2, "threats");
            if (!who) return who.error();
            t.carrier = *who;
            t.start = ns(s, 3);
            t.end = ns(s, 4);
            t.min_d_t = s.real(5);
            run.threats.push_back(t);
            return {};
          });
      !done) {
    return done.error();
  }
  // episodes.confidence came with schema version 5; an older database read without
  // migrating it (read-only) has no such column.
  std::string confidence_column = "NULL";
  {
    auto q =
        db.prepare("SELECT COUNT(*) FROM pragma_table_info('episodes') WHERE name = 'confidence'");
    if (!q) return q.error();
    auto row = q->step();
    if (!row) return row.error();
    if (*row && q->int64(0) > 0) confidence_column = "confidence";
  }
  if (Status done = each_row(
          db,
          "SELECT id, team, robot, start_t_ns, end_t_ns, end_reason, observed_skill, "
          "contact_fraction, "
          "ball_displacement, heading_change, orbit_angle, set_piece, threat_at_start, "
          "sda_skill, e_at_start, d_rho, "
          "d_t, sda_skill_planner, e_planner, sda_skill_hindsight, e_hindsight, pass_id, " +
              confidence_column +
              " FROM episodes WHERE run_id = ?1 "
              "ORDER BY start_t_ns, id",
          run.run_id,
          [&](const Statement& s) -> Status {
            PossessionEpisode e;
            auto who = robot(s, 1, 2, "episodes");
            if (!who) return who.error();
            e.robot = *who;
            e.start = ns(s, 3);
            e.end = ns(s, 4);
            const auto end =
                parse(s.text(5), {EpisodeEnd::kKicked, EpisodeEnd::kLost, EpisodeEnd::kStopped});
            const auto observed =
                parse(s.text(6), {ObservedSkill::kKick, ObservedSkill::kAlignNonDribbling,
                                  ObservedSkill::kDribblingRotate, ObservedSkill::kDribblingMove,
                                  ObservedSkill::kNone});
            if (!end) return bad_value(db, "episodes", s.int64(0), s.text(5));
            if (!observed) return bad_value(db, "episodes", s.int64(0), s.text(6));
            e.end_reason = *end;
            e.observed = *observed;
            e.contact_fraction = s.real(7);
            e.ball_displacement = s.real(8);
            e.heading_change = s.real(9);
            e.orbit_angle = s.real(10);
            e.set_piece = s.int64(11) != 0;
            if (!s.is_null(12)) e.threat_at_start = s.int64(12) != 0;
            e.sda_skill = opt_text(s, 13);
            e.e_at_start = opt_real(s, 14);
            e.d_rho_at_start = opt_real(s, 15);
            e.d_t_at_start = opt_real(s, 16);
            e.sda_skill_planner = opt_text(s, 17);
            e.e_planner = opt_real(s, 18);
            e.sda_skill_hindsight = opt_text(s, 19);
            e.e_hindsight = opt_real(s, 20);
            // The pass the episode's kick made (Table 1's threat columns read it).
            if (!s.is_null(21)) {
              auto it = pass_index.find(s.int64(21));
              if (it == pass_index.end())
                return bad_value(db, "episodes", s.int64(0), "pass_id " + s.text(21));
              e.pass_index = it->second;
            }
            // Rows written before version 5 hold no confidence: labelled by the
            // hand rules, which give 1.
            e.confidence = s.is_null(22) ? 1.0 : s.real(22);
            r.episodes.push_back(e);
            return {};
          });
      !done) {
    return done.error();
  }
  return run;
}

Result<std::optional<StoredRun>> read_run_of_log(Database& db, const std::string& log_path,
                                                 const std::optional<std::string>& config_hash) {
  auto hash = content_hash(log_path);
  if (!hash) return hash.error();
  return read_run(db, *hash, config_hash);
}

}  // namespace skillscope::analyzers::store
