// A stored run read back into the analyzers' value types: the events `analyze` wrote,
// for a front end that replays a log without analysing it again (skillscope-gui --db).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analyzers/events.h"
#include "analyzers/match_analyzer.h"
#include "analyzers/store/database.h"
#include "core/common/result.h"

namespace skillscope::analyzers::store {

struct StoredRun {
  std::int64_t run_id = 0;
  std::string config_hash;
  AnalysisResult result;  // kicks, passes (with their receivers), possession, steals, episodes
  std::vector<ThreatEpisode> threats;
};

// The newest run of the log with `content_hash`, of `config_hash` when one is given;
// nullopt when the database holds none. A stored value that names no known team, outcome
// or skill is an error naming its table and row.
Result<std::optional<StoredRun>> read_run(
    Database& db, const std::string& content_hash,
    const std::optional<std::string>& config_hash = std::nullopt);

// The run with that id (runs.id); an error when there is none.
Result<StoredRun> read_run_by_id(Database& db, std::int64_t run_id);

// The same as read_run for the log file at `log_path`, found by its content hash (a
// renamed log still matches).
Result<std::optional<StoredRun>> read_run_of_log(
    Database& db, const std::string& log_path,
    const std::optional<std::string>& config_hash = std::nullopt);

}  // namespace skillscope::analyzers::store
