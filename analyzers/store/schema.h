// The SQLite schema of an analysis database (documented in docs/database.md).
#pragma once

namespace skillscope::analyzers::store {

// Version 2: passes may end as `own_goal`; match_figures counts an opponent's own goal
// among a team's goals and has `own_goals`. Version 3: the tables of `skillscope compare`
// (comparisons, divergences). Version 4: the counterfactual rollouts of `skillscope
// compare --rollouts` (rollouts). Older databases are migrated in place: the views are
// recreated and the comparison and rollout tables added (kCompareSql, kRolloutsSql); no
// other table changed. Version 5: episodes.confidence, the observed skill's confidence
// (added by ALTER TABLE, kEpisodeConfidenceSql; NULL in rows written before it).
inline constexpr int kSchemaVersion = 5;

// Version 5's change to an older episodes table.
inline constexpr const char* kEpisodeConfidenceSql =
    "ALTER TABLE episodes ADD COLUMN confidence REAL;";

inline constexpr const char* kSchemaSql = R"SQL(
CREATE TABLE logs (
  id INTEGER PRIMARY KEY,
  path TEXT NOT NULL,
  content_hash TEXT NOT NULL UNIQUE,
  yellow_team TEXT,
  blue_team TEXT,
  duration_s REAL
);
CREATE TABLE runs (
  id INTEGER PRIMARY KEY,
  log_id INTEGER NOT NULL REFERENCES logs(id) ON DELETE CASCADE,
  config_hash TEXT NOT NULL,
  tool_version TEXT NOT NULL,
  analysed_at TEXT NOT NULL,
  frames INTEGER NOT NULL,
  running_s REAL NOT NULL,
  yellow_possession_s REAL NOT NULL,
  blue_possession_s REAL NOT NULL,
  UNIQUE (log_id, config_hash)
);
CREATE TABLE kicks (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  t_ns INTEGER NOT NULL,
  team TEXT NOT NULL,
  robot INTEGER NOT NULL,
  x REAL, y REAL, speed REAL, direction REAL,
  chip INTEGER NOT NULL,
  set_piece INTEGER NOT NULL
);
CREATE TABLE passes (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  kick_id INTEGER REFERENCES kicks(id) ON DELETE CASCADE,
  team TEXT NOT NULL,
  robot INTEGER NOT NULL,
  t_ns INTEGER NOT NULL,
  shot INTEGER NOT NULL,
  outcome TEXT NOT NULL,
  receiver_team TEXT,
  receiver_robot INTEGER,
  end_t_ns INTEGER NOT NULL,
  end_x REAL, end_y REAL,
  length REAL NOT NULL,
  goal_confirmed INTEGER NOT NULL
);
CREATE TABLE possession_changes (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  t_ns INTEGER NOT NULL,
  from_team TEXT,
  to_team TEXT,
  robot INTEGER
);
CREATE TABLE steals (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  t_ns INTEGER NOT NULL,
  team TEXT NOT NULL,
  robot INTEGER NOT NULL,
  from_team TEXT NOT NULL
);
CREATE TABLE threats (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  team TEXT NOT NULL,
  robot INTEGER NOT NULL,
  start_t_ns INTEGER NOT NULL,
  end_t_ns INTEGER NOT NULL,
  min_d_t REAL
);
CREATE TABLE episodes (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  team TEXT NOT NULL,
  robot INTEGER NOT NULL,
  start_t_ns INTEGER NOT NULL,
  end_t_ns INTEGER NOT NULL,
  end_reason TEXT NOT NULL,
  observed_skill TEXT NOT NULL,
  contact_fraction REAL, ball_displacement REAL, heading_change REAL, orbit_angle REAL,
  set_piece INTEGER NOT NULL,
  threat_at_start INTEGER,
  sda_skill TEXT,
  e_at_start REAL, d_rho REAL, d_t REAL,
  sda_skill_planner TEXT, e_planner REAL,
  sda_skill_hindsight TEXT, e_hindsight REAL,
  pass_id INTEGER REFERENCES passes(id) ON DELETE SET NULL,
  confidence REAL
);
CREATE TABLE frame_decisions (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  t_ns INTEGER NOT NULL,
  team TEXT NOT NULL,
  robot INTEGER NOT NULL,
  skill TEXT NOT NULL,
  e REAL, a INTEGER, p INTEGER, d_rho REAL, d_t REAL,
  target_x REAL, target_y REAL
);
CREATE INDEX kicks_run ON kicks(run_id, t_ns);
CREATE INDEX passes_run ON passes(run_id, t_ns);
CREATE INDEX episodes_run ON episodes(run_id, start_t_ns);
CREATE INDEX frame_decisions_run ON frame_decisions(run_id, t_ns);
)SQL";

// Version 3: skill variants compared on a log (`skillscope compare`, docs/compare.md).
inline constexpr const char* kCompareSql = R"SQL(
CREATE TABLE IF NOT EXISTS comparisons (
  id INTEGER PRIMARY KEY,
  log_id INTEGER NOT NULL REFERENCES logs(id) ON DELETE CASCADE,
  baseline_hash TEXT NOT NULL,
  variant_hash TEXT NOT NULL,
  baseline_name TEXT NOT NULL,
  variant_name TEXT NOT NULL,
  team TEXT NOT NULL,
  tool_version TEXT NOT NULL,
  compared_at TEXT NOT NULL,
  baseline_decisions INTEGER NOT NULL,
  variant_decisions INTEGER NOT NULL,
  carrier_frames INTEGER NOT NULL,
  both_frames INTEGER NOT NULL,
  agree_frames INTEGER NOT NULL,
  confusion TEXT NOT NULL,
  UNIQUE (log_id, baseline_hash, variant_hash, team)
);
CREATE TABLE IF NOT EXISTS divergences (
  id INTEGER PRIMARY KEY,
  comparison_id INTEGER NOT NULL REFERENCES comparisons(id) ON DELETE CASCADE,
  rank INTEGER NOT NULL,
  team TEXT NOT NULL,
  robot INTEGER NOT NULL,
  first_frame INTEGER NOT NULL,
  last_frame INTEGER NOT NULL,
  frames INTEGER NOT NULL,
  start_t_ns INTEGER NOT NULL,
  end_t_ns INTEGER NOT NULL,
  baseline_skill TEXT NOT NULL,
  variant_skill TEXT NOT NULL,
  baseline_branch TEXT, variant_branch TEXT,
  e_baseline REAL, e_variant REAL,
  a_baseline INTEGER, a_variant INTEGER,
  p_baseline INTEGER, p_variant INTEGER,
  d_rho REAL, d_t REAL
);
CREATE INDEX IF NOT EXISTS divergences_comparison ON divergences(comparison_id, rank);
)SQL";

// Version 4: counterfactual rollouts per divergent span and side (`skillscope compare
// --rollouts`, docs/compare.md); span_rank is the span's rank in `divergences`.
inline constexpr const char* kRolloutsSql = R"SQL(
CREATE TABLE IF NOT EXISTS rollouts (
  id INTEGER PRIMARY KEY,
  comparison_id INTEGER NOT NULL REFERENCES comparisons(id) ON DELETE CASCADE,
  span_rank INTEGER NOT NULL,
  side TEXT NOT NULL,
  config_hash TEXT NOT NULL,
  team TEXT NOT NULL,
  robot INTEGER NOT NULL,
  start_t_ns INTEGER NOT NULL,
  rollouts INTEGER NOT NULL,
  completed INTEGER NOT NULL,
  kept INTEGER NOT NULL,
  lost INTEGER NOT NULL,
  out_of_field INTEGER NOT NULL,
  timeouts INTEGER NOT NULL,
  success_rate REAL,
  ci_lo REAL, ci_hi REAL,
  difference REAL, diff_lo REAL, diff_hi REAL,
  horizon_s REAL NOT NULL,
  opponent TEXT NOT NULL,
  pressers INTEGER NOT NULL,
  seed INTEGER NOT NULL
);
CREATE INDEX IF NOT EXISTS rollouts_comparison ON rollouts(comparison_id, span_rank);
)SQL";

// The statistics views; dropped and recreated when an older schema is migrated.
inline constexpr const char* kViewsSql = R"SQL(
-- The paper's Table 1: per run, team and observed skill (set pieces left out).
CREATE VIEW table1 AS
SELECT e.run_id, e.team, e.observed_skill,
       SUM(e.end_reason = 'kicked') AS uses_success,
       COUNT(*) AS uses_total,
       SUM(e.threat_at_start = 1 AND p.id IS NOT NULL AND p.shot = 0 AND p.outcome = 'completed') AS threat_pass_success,
       SUM(e.threat_at_start = 1 AND p.id IS NOT NULL AND p.shot = 0) AS threat_pass_total,
       SUM(e.threat_at_start IS NULL) AS threat_unknown
FROM episodes e LEFT JOIN passes p ON p.id = e.pass_id
WHERE e.set_piece = 0 AND e.observed_skill <> 'none'
GROUP BY e.run_id, e.team, e.observed_skill;

-- Observed skill against the SDA's choice at the episode's start.
CREATE VIEW sda_agreement AS
SELECT e.run_id, e.team,
       SUM(e.sda_skill = e.observed_skill) AS agree_total,
       SUM(e.sda_skill = e.observed_skill AND e.end_reason = 'kicked') AS agree_success,
       SUM(e.sda_skill <> e.observed_skill) AS differ_total,
       SUM(e.sda_skill <> e.observed_skill AND e.end_reason = 'kicked') AS differ_success
FROM episodes e
WHERE e.set_piece = 0 AND e.observed_skill <> 'none' AND e.sda_skill IS NOT NULL
GROUP BY e.run_id, e.team;

-- The usual match figures per run and team.
CREATE VIEW match_figures AS
SELECT r.id AS run_id, t.team,
       CASE t.team WHEN 'yellow' THEN r.yellow_possession_s ELSE r.blue_possession_s END AS possession_s,
       r.running_s,
       (SELECT COUNT(*) FROM passes p WHERE p.run_id = r.id AND p.team = t.team AND p.shot = 0) AS passes,
       (SELECT COUNT(*) FROM passes p WHERE p.run_id = r.id AND p.team = t.team AND p.shot = 0 AND p.outcome = 'completed') AS passes_completed,
       (SELECT COUNT(*) FROM passes p WHERE p.run_id = r.id AND p.receiver_team = t.team AND p.team <> t.team AND p.outcome = 'intercepted') AS interceptions,
       (SELECT COUNT(*) FROM steals s WHERE s.run_id = r.id AND s.team = t.team) AS steals,
       (SELECT COUNT(*) FROM passes p WHERE p.run_id = r.id AND p.team = t.team AND p.shot = 1) AS shots,
       (SELECT COUNT(*) FROM passes p WHERE p.run_id = r.id AND
          ((p.team = t.team AND p.outcome = 'goal') OR (p.team <> t.team AND p.outcome = 'own_goal'))) AS goals,
       (SELECT COUNT(*) FROM passes p WHERE p.run_id = r.id AND p.team = t.team AND p.outcome = 'own_goal') AS own_goals
FROM runs r CROSS JOIN (SELECT 'yellow' AS team UNION ALL SELECT 'blue') t;
)SQL";

inline constexpr const char* kDropViewsSql =
    "DROP VIEW IF EXISTS table1; DROP VIEW IF EXISTS sda_agreement; DROP VIEW IF EXISTS "
    "match_figures;";

}  // namespace skillscope::analyzers::store
