// `skillscope compare` over one log: the world fused once, every variant deciding on the
// same frames through run_decisions, the analyzers' episodes beside them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/compare/divergence.h"
#include "analyzers/compare/observational.h"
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
  // Per variant, a group id: variants of one group share the planner's targets, computed
  // once per frame. Only for configs equal but for the SDA's own parameters (skills.sda,
  // which the planner does not read; `skillscope compare` groups them so). Empty: none.
  std::vector<std::size_t> target_groups;
};

struct LogComparison {
  store::LogRecord log;
  std::uint64_t frames = 0;
  std::vector<std::uint64_t> decisions;   // per variant
  std::vector<DecisionComparison> pairs;  // variant v (v >= 1) against the baseline, at v - 1
  std::vector<EpisodeChoice> episodes;
  std::vector<std::vector<VariantDecision>> rows;  // per variant, with keep_decisions
  bool complete = true;                            // false when the log ended in a fault
  std::vector<Error> problems;
};

// Fails only when the log cannot be opened or hashed; problems met while reading are
// kept and the comparison covers what was read. The result is the same for any `jobs`.
Result<LogComparison> compare_log(const std::string& path, const CompareOptions& options);

}  // namespace skillscope::analyzers
