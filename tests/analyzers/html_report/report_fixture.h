// The report of a sample log, analysed once per test executable.
#pragma once

#include <string>

#include "analyzers/html_report/match_report.h"

namespace skillscope::testing {

// match_seed1's report with the default configuration.
const analyzers::html::MatchReport& sample_report();
// Occurrences of `needle` in `hay`.
std::size_t count_of(const std::string& hay, const std::string& needle);

}  // namespace skillscope::testing
