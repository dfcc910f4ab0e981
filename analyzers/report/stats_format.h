// Table 1 and the match figures as Markdown, CSV, LaTeX or JSON.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analyzers/store/stats_query.h"

namespace skillscope::analyzers::report {

enum class Format { kMarkdown, kCsv, kLatex, kJson };
std::optional<Format> parse_format(std::string_view name);  // md, csv, latex, json

std::string format_stats(const std::vector<store::MatchStats>& stats, Format format);

}  // namespace skillscope::analyzers::report
