// A comparison's counts and divergent spans into the analysis database (tables
// `comparisons` and `divergences`, docs/database.md).
#pragma once

#include <optional>
#include <string>

#include "analyzers/compare/compare_report.h"
#include "analyzers/compare/rollout_report.h"
#include "analyzers/store/database.h"

namespace skillscope::analyzers {

// Every variant of `log` against the baseline, in one transaction; a comparison of the
// same log, variants and team is replaced. `team`: "yellow", "blue" or "both".
// `rollouts`: the report's counterfactual rollouts, of which those of log `log_index` are
// stored with it (table `rollouts`, rollout_store.h).
Status write_comparisons(store::Database& db, const LogComparison& log,
                         const std::vector<Variant>& variants, const std::string& team,
                         const std::string& tool_version, const RolloutReport* rollouts = nullptr,
                         std::size_t log_index = 0);

// The stored comparisons (of logs whose path matches `log_glob`, when given) as a report
// table: `skillscope stats --comparisons`. A database from before schema version 3 has none.
Result<report::Table> stored_comparisons(store::Database& db,
                                         const std::optional<std::string>& log_glob);

}  // namespace skillscope::analyzers
