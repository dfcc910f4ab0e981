// The one range check of the config file's parts (skills, analyzers, simulator, fusion):
// lo <= value <= hi (lo < value when lo_open), finite, with one message format naming the
// field, e.g. "skills.sda.delta = 1.5 is out of range: expected [0, 1]".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace skillscope {

struct RangeCheck {
  std::string field;  // text-format path, e.g. "analyzers.kick.window"
  double value = 0, lo = 0, hi = 0;
  bool lo_open = false;
};

// The message for a value out of range, or nullopt when it is in range.
std::optional<std::string> range_error(const RangeCheck& check);

// The first check that fails, as an error of `source` (the file); Ok when all pass.
Status check_ranges(const std::vector<RangeCheck>& checks, const std::string& source);

}  // namespace skillscope
