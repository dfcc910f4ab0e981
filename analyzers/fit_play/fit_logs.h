// Fitting the play of a log's teams end to end: each log through the analyzers (without
// the skills replay, which the fit does not use) while its frames are recorded, the
// samples of every log pooled per team, then fitted.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/fit_play/play_fit.h"
#include "analyzers/log_analysis.h"
#include "core/common/result.h"

namespace skillscope::analyzers::fit_play {

struct FitLogsOptions {
  LogAnalysisOptions analysis;  // its skills are ignored
  FitOptions fit;
  std::optional<world::TeamColor> team;  // nullopt: both, yellow first
  // Called with each problem met while reading (the analysis covers what was read).
  std::function<void(const Error&)> on_problem;
};

// Fails when a log cannot be opened; problems while reading go to on_problem.
Result<std::vector<TeamFit>> fit_logs(const std::vector<std::string>& logs,
                                      const FitLogsOptions& options);

}  // namespace skillscope::analyzers::fit_play
