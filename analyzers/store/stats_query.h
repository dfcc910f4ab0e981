// Reads Table 1, the SDA agreement and the match figures back from an analysis database.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analyzers/store/database.h"

namespace skillscope::analyzers::store {

struct SkillStats {
  std::string skill;  // K, A_ND, D_R, D_M
  int uses_success = 0, uses_total = 0;
  int threat_pass_success = 0, threat_pass_total = 0;
  int threat_unknown = 0;  // episodes whose threat at start was not evaluated
};

struct Agreement {
  int agree_total = 0, agree_success = 0, differ_total = 0, differ_success = 0;
};

struct MatchFigures {
  double possession_s = 0, running_s = 0;
  int passes = 0, passes_completed = 0, interceptions = 0, steals = 0, shots = 0, goals = 0;
};

struct TeamStats {
  std::string color;  // yellow | blue
  std::string name;
  std::vector<SkillStats> skills;  // in the order K, A_ND, D_R, D_M
  std::optional<Agreement> agreement;
  MatchFigures figures;
};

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
