#pragma once
// The median of a sample (the mean of the middle two when it has an even count; NaN when empty).
#include <algorithm>
#include <cmath>
#include <vector>

namespace bowc::bench {

inline double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace bowc::bench
