// Which variants may share the planner's targets (compare_run.h, CompareOptions::
// target_groups): those whose skills parts are equal but for skills.sda (Algorithm 1 and
// eq. (1), (2), which the planner does not read).
#pragma once

#include <cstddef>
#include <vector>

#include "skillscope_config.pb.h"

namespace skillscope::analyzers {

// One group id per config, in order of first appearance (0, 1, ...); unset fields count as
// their defaults, so a file that spells out a default groups with one that leaves it out.
std::vector<std::size_t> planner_target_groups(const std::vector<config::Config>& configs);

}  // namespace skillscope::analyzers
