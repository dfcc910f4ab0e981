// The p-th percentile (0..1) of a sample, by rank: the benchmarks' latency tails.
#pragma once

#include <algorithm>
#include <vector>

namespace skillscope::bench {

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace skillscope::bench
