// `skillscope compare` over one log: the world fused once, every variant deciding on the
// same frames through run_decisions, the analyzers' episodes beside them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/compare/divergence.h"
#include "analyzers/compare/observational.h"
#include "analyzers/match_analyzer.h"
#include "analyzers/store/run_writer.h"
#include "core/common/result.h"
#include "core/skills/skills_config.h"
#include "core/world/world_options.h"

namespace skillscope::analyzers {

struct CompareOptions {
  std::vector<skills::SkillsConfig> variants;  // the first is the baseline
  AnalyzerConfig analyzers;                    // the baseline's: episodes and span merging
  world::WorldOptions world;
  std::optional<world::TeamColor> team;  // nullopt: both
  unsigned jobs = 1;                     // run_decisions' threads per variant
  bool keep_decisions = false;           // keep every variant's decisions in the result
  // Run the skills too and count frames whose commands differ beyond this as divergent
  // (command spans); nullopt: choices only (the skills are not run).
  std::optional<CommandTolerance> commands;
  // Per variant, a group id: variants of one group share the planner's targets, computed
  // once per frame. Only for configs equal but for the SDA's own parameters (skills.sda,
  // which the planner does not read; `skillscope compare` groups them so). Empty: none.
  std::vector<std::size_t> target_groups;
};

// One team's possessions in a log as the match's ground truth counts them (docs/compare.md,
// "What it estimates"): each kick of the team and each steal from it ends one. `ends`: the
// times that end one or hand the ball to the other team (a kick of the team, a steal from
// it, a possession change away from it), in time order, to group spans into possessions.
struct TeamPossessions {
  std::uint64_t kicks = 0, steals = 0;
  std::vector<Timestamp> ends;
  std::uint64_t count() const { return kicks + steals; }
};

// A stretch of the log where play was not running (a STOP, a placement, a kick-off being
// prepared): a divergence there is no possession of play, unless the stretch leads to the
// team's own restart (`restart`), which a rollout then starts from.
struct StoppedPlay {
  Timestamp start, end;
  std::optional<world::TeamColor> restart;
};

struct LogComparison {
  store::LogRecord log;
  std::uint64_t frames = 0;
  std::vector<std::uint64_t> decisions;   // per variant
  std::vector<DecisionComparison> pairs;  // variant v (v >= 1) against the baseline, at v - 1
  std::vector<EpisodeChoice> episodes;
  std::array<TeamPossessions, 2> possessions;      // by TeamColor
  std::vector<StoppedPlay> stopped;                // in time order
  std::vector<std::vector<VariantDecision>> rows;  // per variant, with keep_decisions
  bool complete = true;                            // false when the log ended in a fault
  std::vector<Error> problems;
};

// Adds a frame to the stretches of stopped play.
void track_stopped(const world::WorldFrame& frame, std::vector<StoppedPlay>& stopped);
// The possessions of both teams in an analysis' kicks, steals and possession changes.
std::array<TeamPossessions, 2> team_possessions(const AnalysisResult& analysis);

// Fails only when the log cannot be opened or hashed; problems met while reading are
// kept and the comparison covers what was read. The result is the same for any `jobs`.
Result<LogComparison> compare_log(const std::string& path, const CompareOptions& options);

}  // namespace skillscope::analyzers
