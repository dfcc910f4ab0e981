// Stable text, CSV and JSON Lines renderings of decision rows (docs/skills.md lists the
// columns). Numbers are printed with fixed precision so equal results give equal bytes.
#pragma once

#include <ostream>
#include <string>

#include "core/skills/decision_run.h"

namespace skillscope::skills {

enum class DecisionFormat { kText, kCsv, kJson };

// The header line (text and CSV); nothing for JSON Lines, whose rows carry the hash.
void write_decision_header(std::ostream& out, DecisionFormat format, const std::string& config_hash);
void write_decision(std::ostream& out, DecisionFormat format, const DecisionRow& row,
                    const std::string& config_hash);

}  // namespace skillscope::skills
