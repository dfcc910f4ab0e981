// The counterfactual rollouts into the analysis database (table `rollouts`, schema version
// 4, docs/database.md): one row per divergent span and side, beside the span's row of
// `divergences` (same comparison, same rank).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/compare/rollout_report.h"
#include "analyzers/store/database.h"

namespace skillscope::analyzers {

// The rollouts of `spans` (of one log and pair) under comparison `comparison_id`; inside the
// caller's transaction.
Status insert_rollouts(store::Database& db, std::int64_t comparison_id,
                       const std::vector<const SpanRollouts*>& spans,
                       const RolloutSettings& settings, const std::string& baseline_hash,
                       const std::string& variant_hash);

// The stored rollouts (of logs whose path matches `log_glob`) as a report table: `skillscope
// stats --comparisons`. A database from before schema version 4 has none.
Result<report::Table> stored_rollouts(store::Database& db,
                                      const std::optional<std::string>& log_glob);

}  // namespace skillscope::analyzers
