// The Wilson score interval of a binomial proportion: the intervals of `skillscope
// compare`'s observational estimate (docs/compare.md).
#pragma once

#include <cstdint>

namespace skillscope::analyzers {

// z of a two-sided 95% interval.
inline constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double lo = 0, hi = 1;
};

// The interval of successes out of n at the given z; [0, 1] when n is 0.
Interval wilson_interval(std::uint64_t successes, std::uint64_t n, double z = kZ95);

}  // namespace skillscope::analyzers
