#include "core/common/range_check.h"

#include <cmath>
#include <cstdio>

namespace skillscope {

std::optional<std::string> range_error(const RangeCheck& c) {
  const bool ok =
      std::isfinite(c.value) && (c.lo_open ? c.value > c.lo : c.value >= c.lo) && c.value <= c.hi;
  if (ok) return std::nullopt;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s = %g is out of range: expected %s%g, %g]", c.field.c_str(),
                c.value, c.lo_open ? "(" : "[", c.lo, c.hi);
  return std::string(buf);
}

Status check_ranges(const std::vector<RangeCheck>& checks, const std::string& source) {
  for (const auto& c : checks) {
    if (auto message = range_error(c)) return Error{source, std::nullopt, *message};
  }
  return Status::Ok();
}

}  // namespace skillscope
