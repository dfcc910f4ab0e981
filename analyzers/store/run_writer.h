// Stores one analysed log as one run, in one transaction: a re-run with the same
// configuration replaces the log's earlier rows, and a crash leaves nothing half-written.
#pragma once

#include <string>
#include <vector>

#include "analyzers/match_analyzer.h"
#include "analyzers/store/database.h"

namespace skillscope::analyzers::store {

struct LogRecord {
  std::string path;
  std::string content_hash;  // of the file's bytes (see content_hash.h)
  std::string yellow_team, blue_team;
  double duration_s = 0;
};

struct RunRecord {
  std::string config_hash;
  std::string tool_version;
};

// One SDA decision on one frame (the optional per-frame table).
struct FrameDecisionRow {
  Timestamp time;
  RobotId robot;
  std::string skill;
  double e = 0;
  bool aligned = false, threat = false;
  double d_rho = 0, d_t = 0;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
};

// Returns the run id.
Result<std::int64_t> write_run(Database& db, const LogRecord& log, const RunRecord& run,
                               const AnalysisResult& result,
                               const std::vector<ThreatEpisode>& threats = {},
                               const std::vector<FrameDecisionRow>& frames = {});

const char* team_text(world::TeamColor t);
// The current UTC time as stored in the runs and comparisons tables ("2026-12-17T08:00:00Z").
std::string now_utc();

// The log's row (inserted, or updated when its content is known) and its id; call inside
// the writer's transaction.
Result<std::int64_t> upsert_log(Database& db, const LogRecord& log);

}  // namespace skillscope::analyzers::store
