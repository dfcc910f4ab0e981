// The analyzers' part of the project config: range checks and translation to AnalyzerConfig.
#pragma once

#include <string>

#include "analyzers/analyzer_config.h"
#include "core/common/result.h"
#include "skillscope_config.pb.h"

namespace skillscope::analyzers {

// Every field in range; the error names it, e.g. "analyzers.kick.window".
Status validate_analyzer_config(const config::AnalyzersConfig& cfg, const std::string& source);

// Unset fields take the proto defaults; angles become radians.
AnalyzerConfig analyzer_config_from(const config::AnalyzersConfig& cfg);

}  // namespace skillscope::analyzers
