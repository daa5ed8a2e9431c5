// The p-quantile of a sample (nearest rank), for timing reports (apps and scenario results).
#pragma once
#include <algorithm>
#include <vector>

namespace skinwbc::control {

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

}  // namespace skinwbc::control
