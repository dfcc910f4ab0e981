// Helpers of the live tests: a log's records fed to a live session, analyses compared.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analyzers/live/live_session.h"
#include "analyzers/log_analysis.h"

namespace skillscope::testing {

struct LoggedRecord {
  std::int64_t ns = 0;
  std::int32_t type = 0;
  std::vector<std::uint8_t> payload;
};

// Every record of a log, in order.
std::vector<LoggedRecord> read_records(const std::string& path);
// The default analysis options `analyze` uses (the skills engine's config included).
analyzers::LogAnalysisOptions default_analysis_options();
// A text that differs when two analyses differ in any event, figure or Table 1 count.
std::string analysis_summary(const analyzers::LogAnalysis& a);

}  // namespace skillscope::testing
