// A comparison that `skillscope compare --db` stored, read back for one log and pair of
// configs (the GUI's variant view): its counts and divergent spans (docs/database.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/compare/divergence.h"
#include "analyzers/store/database.h"
#include "core/common/result.h"

namespace skillscope::analyzers {

struct StoredComparison {
  std::int64_t id = 0;
  std::string baseline_name, variant_name, team;
  std::uint64_t carrier_frames = 0, both_frames = 0, agree_frames = 0;
  // In rank order (longest first), as compare_decisions gave them. t_start and t_end are
  // seconds after `origin` (read_comparison's argument); each side's decision holds what
  // the table keeps: skill, branch, E, A, P, d_rho and d_T.
  std::vector<DivergentSpan> spans;
};

// The comparison of the log with `content_hash`, baseline and variant config hashes and
// `team` ("yellow", "blue", "both"); nullopt when the database holds none (also a database
// from before schema version 3). A stored skill or branch that is not known is an error
// naming the divergence row and the column.
Result<std::optional<StoredComparison>> read_comparison(store::Database& db,
                                                        const std::string& content_hash,
                                                        const std::string& baseline_hash,
                                                        const std::string& variant_hash,
                                                        const std::string& team, Timestamp origin);

}  // namespace skillscope::analyzers
