// Table 1, the SDA agreement and the match figures of the runs an analysis database holds:
// each run's events read back and counted by analyzers::team_stats (analyzers/table1.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analyzers/store/database.h"
#include "analyzers/table1.h"

namespace skillscope::analyzers::store {

struct MatchStats {
  std::int64_t run_id = 0;
  std::string log_path, config_hash, tool_version;
  double duration_s = 0;
  std::vector<TeamStats> teams;  // yellow, blue (filtered by name when asked)
};

struct StatsFilter {
  std::optional<std::string> log_pattern;  // SQL GLOB on the log path, e.g. "*final*"
  std::optional<std::string> team;         // team name as the referee gives it, or yellow/blue
};

Result<std::vector<MatchStats>> query_stats(Database& db, const StatsFilter& filter);

}  // namespace skillscope::analyzers::store
