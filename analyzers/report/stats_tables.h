// One team's Table 1, SDA agreement and match figures as report tables (table_format.h),
// with the same cells as `stats --format md`: for front ends that lay them out themselves
// (the HTML report).
#pragma once

#include <string>

#include "analyzers/report/table_format.h"
#include "analyzers/table1.h"

namespace skillscope::analyzers::report {

// Skill, "Total # of uses (Success/Total)", "P + Pass (Success/Total)".
Table table1_table(const TeamStats& team);
// "agrees S/T successful, differs S/T successful", or "n/a" without an SDA choice.
std::string agreement_text(const TeamStats& team);
// possession, passes (completed), interceptions, steals, shots, goals.
Table figures_table(const TeamStats& team);

}  // namespace skillscope::analyzers::report
