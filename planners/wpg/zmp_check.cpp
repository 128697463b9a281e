#include "planners/wpg/zmp_check.hpp"

#include <algorithm>
#include <cmath>

namespace footlab::planners::wpg {

ZmpIdentityCheck check_zmp_identity(const Sequence& seq, const Pendulum& pendulum, double h,
                                    bool one_sided_near_breaks) {
  ZmpIdentityCheck c;
  const double w2 = pendulum.g / pendulum.z_c;
  const std::vector<double> breaks = seq.breakpoints();
  for (double b : breaks) {
    const double eps = 1e-9;
    c.max_velocity_jump = std::max(c.max_velocity_jump, (seq.at(b + eps).com_velocity - seq.at(b - eps).com_velocity).norm());
  }
  const std::size_t n = static_cast<std::size_t>(std::floor(seq.duration() / h));
  // A breakpoint strictly inside (a, b), or at its centre.
  auto break_between = [&](double a, double b) {
    auto it = std::upper_bound(breaks.begin(), breaks.end(), a);
    return it != breaks.end() && *it < b;
  };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double t = static_cast<double>(i) * h;
    const State s = seq.at(t);
    c.max_analytic_error = std::max(c.max_analytic_error, (s.zmp - (s.com - s.com_acceleration / w2)).norm());
    // CoM'' = w^2 (CoM - ZMP) is continuous even where CoM' jumps, so a one-sided stencil on a
    // smooth side recovers it.
    const double span = h * (1 + 1e-9);
    Eigen::Vector2d acc;
    if (!one_sided_near_breaks || !break_between(t - span, t + span)) {
      acc = (seq.at(t + h).com - 2 * s.com + seq.at(t - h).com) / (h * h);
    } else {
      const double dir = !break_between(t, t + 3 * span) ? 1.0 : (!break_between(t - 3 * span, t) ? -1.0 : 0.0);
      if (dir == 0.0) continue;  // squeezed between two breakpoints
      acc = (2 * s.com - 5 * seq.at(t + dir * h).com + 4 * seq.at(t + 2 * dir * h).com - seq.at(t + 3 * dir * h).com) /
            (h * h);
      ++c.one_sided;
    }
    c.max_fd_error = std::max(c.max_fd_error, (s.zmp - (s.com - acc / w2)).norm());
    ++c.points;
  }
  return c;
}

}  // namespace footlab::planners::wpg
