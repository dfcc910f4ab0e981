// The comparison of skill variants over logs as report tables (analyzers/report), per log
// and over all logs: summary, confusion matrices, branch changes, divergent spans,
// episodes and the observational estimate (docs/compare.md).
#pragma once

#include <string>
#include <vector>

#include "analyzers/compare/compare_run.h"
#include "analyzers/report/table_format.h"

namespace skillscope::analyzers {

struct Variant {
  std::string name;  // the file as given, or "default"
  std::string hash;  // of the whole config file
};

struct ComparisonReport {
  std::vector<Variant> variants;  // the first is the baseline
  std::vector<LogComparison> logs;
  std::vector<DecisionComparison> pooled;  // over all logs, per variant v >= 1 at v - 1
  std::vector<EpisodeChoice> episodes;     // of all logs
  std::vector<VariantEstimate> estimates;  // over all logs
};

// Pools the logs' counts, spans and episodes and computes the estimate.
ComparisonReport make_report(std::vector<Variant> variants, std::vector<LogComparison> logs);

struct ReportOptions {
  std::size_t max_spans = 20;  // spans listed per scope (all are stored)
  bool episodes = false;       // list every episode with each variant's choice
};

std::vector<report::Table> report_tables(const ComparisonReport& r, const ReportOptions& options);

// Each variant against the baseline on the observational estimate, per threat split: its
// rate and 95% Wilson interval beside the baseline's, and a verdict read from the two
// intervals ("higher" or "lower" when they do not overlap, else "no clear difference").
// The report page's summary of a comparison; an association, like the estimate itself.
report::Table verdict_table(const ComparisonReport& r);

}  // namespace skillscope::analyzers
