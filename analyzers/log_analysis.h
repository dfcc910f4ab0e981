// One log from file to analysis result: the world stream, every analyzer, the log's facts.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/match_analyzer.h"
#include "analyzers/store/run_writer.h"
#include "core/common/result.h"
#include "core/world/world_options.h"

namespace skillscope::analyzers {

struct LogAnalysisOptions {
  AnalyzerConfig config;
  world::WorldOptions world;
  EpisodeEvaluator evaluator;  // threat and SDA at each episode's start; may be empty
  // Called on every frame after the analyzers saw it (per-frame decisions, progress).
  std::function<void(const world::WorldFrame&)> on_frame;
};

struct LogAnalysis {
  store::LogRecord log;
  AnalysisResult result;
  bool complete = true;         // false when the log ended in a fault
  std::vector<Error> problems;  // everything reported while reading
};

// Fails only when the log cannot be opened or hashed; problems met while reading are
// kept in `problems` and the analysis covers what was read.
Result<LogAnalysis> analyze_log(const std::string& path, LogAnalysisOptions options);

}  // namespace skillscope::analyzers
