#include "support/timing.hpp"

#include <algorithm>
#include <limits>

#include "support/cpu_time.hpp"

namespace footlab::support {

std::vector<double> interleaved_cpu_seconds(std::size_t rounds, const std::vector<std::function<void()>>& contenders) {
  std::vector<double> best(contenders.size(), std::numeric_limits<double>::infinity());
  for (std::size_t r = 0; r < rounds; ++r)
    for (std::size_t k = 0; k < contenders.size(); ++k) {
      const double t0 = thread_cpu_seconds();
      contenders[k]();
      best[k] = std::min(best[k], thread_cpu_seconds() - t0);
    }
  return best;
}

TimingOrder compare_timings(double a, double b, double tie) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  if (hi <= (1 + tie) * lo) return TimingOrder::tie;
  return a < b ? TimingOrder::faster : TimingOrder::slower;
}

const char* to_string(TimingOrder order) {
  switch (order) {
    case TimingOrder::faster: return "faster";
    case TimingOrder::tie: return "tie";
    case TimingOrder::slower: return "slower";
  }
  return "?";
}

}  // namespace footlab::support
