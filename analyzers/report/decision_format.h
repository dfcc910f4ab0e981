// Stable text, CSV and JSON Lines renderings of skills::run_decisions rows (docs/skills.md lists
// the columns). Numbers are printed with fixed precision so equal results give equal bytes.
#pragma once

#include <ostream>
#include <string>

#include "core/skills/decision_run.h"

namespace skillscope::analyzers {

enum class DecisionFormat { kText, kCsv, kJson };

// The header line (text and CSV); nothing for JSON Lines, whose rows carry the hash.
void write_decision_header(std::ostream& out, DecisionFormat format,
                           const std::string& config_hash);
void write_decision(std::ostream& out, DecisionFormat format, const skills::DecisionRow& row,
                    const std::string& config_hash);

}  // namespace skillscope::analyzers
