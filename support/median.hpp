#pragma once
// The median of measured values (0 for none): the mean of the two middle ones for an even count.
#include <algorithm>
#include <vector>

namespace footlab::support {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace footlab::support
