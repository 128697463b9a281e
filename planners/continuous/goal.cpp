#include "planners/continuous/goal.hpp"
#include "planners/continuous/phase_one.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>

namespace footlab::planners::continuous {

namespace {
Part part_of(robot::Side side) { return side == robot::Side::left ? Part::left : Part::right; }
// Φ's centre for a point p of `part` at the part's local position u (Φ_L frame, mirrored for Φ_R).
PhiConfig config_holding(Vec2 p, double theta, Part part, Vec2 u) {
  const Vec2 local{u.x, part == Part::left ? u.y : -u.y};
  return {p - rotate(local, theta), theta, 0};
}
}  // namespace

std::optional<PhiConfig> start_config(const Validity& validity, const FootPose& support, robot::Side side) {
  const ContinuousModel& m = validity.model();
  const double r2 = m.phi.r / 2, h2 = m.phi.h / 2, mid = (r2 + h2) / 2, half = (r2 - h2) / 2;
  const Part part = part_of(side);
  for (const Vec2 u : {Vec2{0, mid}, Vec2{0, mid + half / 2}, Vec2{0, mid - half / 2}, Vec2{half, mid}, Vec2{-half, mid}}) {
    const PhiConfig c = config_holding(support.p, support.theta, part, u);
    if (validity.valid(c)) return c;
  }
  return std::nullopt;
}

PhiConfig goal_config(const ContinuousModel& m, const GoalDisk& goal, Part part, double theta) {
  return config_holding(goal.centre, theta, part, {0, (m.phi.r / 2 + m.phi.h / 2) / 2});
}

std::optional<GoalFoot> goal_foot(const Validity& validity, const PhiConfig& c, const GoalDisk& goal) {
  for (Part part : {Part::left, Part::right})
    for (std::size_t i = 0; i < 16; ++i) {
      // i = 0: the centre; then Halton points of the disk (polar with sqrt for uniformity).
      const double rho = i == 0 ? 0 : goal.radius * std::sqrt(halton(i, 2)), phi = 2 * M_PI * halton(i, 3);
      const FootPose f{goal.centre + Vec2{rho * std::cos(phi), rho * std::sin(phi)}, c.theta};
      if (validity.pose_in_part(c, part, f) && validity.lower_box_free(f)) return GoalFoot{part, f};
    }
  return std::nullopt;
}

bool segment_valid(const Validity& v, const PhiConfig& a, const PhiConfig& b) {
  const int n = 1 + static_cast<int>(std::max({distance(a.c, b.c) / 0.01, std::abs(b.theta - a.theta) / (M_PI / 180),
                                               std::abs(b.delta - a.delta) / 0.01}));
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    if (!v.valid({a.c + u * (b.c - a.c), a.theta + u * (b.theta - a.theta), a.delta + u * (b.delta - a.delta)})) return false;
  }
  return true;
}

std::vector<PhiConfig> orient_along_motion(const Validity& v, const std::vector<PhiConfig>& path, double piece) {
  if (path.size() < 2) return path;
  std::vector<PhiConfig> dense{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const PhiConfig &a = path[i - 1], &b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a.c, b.c) / piece)));
    for (int k = 1; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      dense.push_back({a.c + u * (b.c - a.c), a.theta + u * (b.theta - a.theta), a.delta + u * (b.delta - a.delta)});
    }
  }
  // Each inner state is kept or turned to the direction of motion with δ = 0 (when that state is
  // valid). A turned state next to a kept one often cannot be reached (the upper box sweeps its
  // diagonal while Φ turns in place) although a run of turned states can: the choice is made for
  // the whole path at once, by dynamic programming over {kept, turned} per state, an edge being
  // allowed when its segment is valid (kept -> kept is the planner's own path), the fewest kept
  // states the aim.
  const std::size_t n = dense.size();
  constexpr std::size_t kept = 0, turned = 1, none = 2;
  std::vector<std::array<std::optional<PhiConfig>, 2>> option(n);
  for (std::size_t i = 0; i < n; ++i) option[i][kept] = dense[i];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 d = dense[i + 1].c - dense[i - 1].c;
    if (norm(d) < 1e-9) continue;
    const PhiConfig t{dense[i].c, dense[i].theta + std::remainder(std::atan2(d.y, d.x) - dense[i].theta, 2 * M_PI), 0};
    if (v.valid(t)) option[i][turned] = t;
  }
  auto shortest_turn = [](const PhiConfig& a, PhiConfig b) {
    b.theta = a.theta + std::remainder(b.theta - a.theta, 2 * M_PI);
    return b;
  };
  constexpr std::size_t kUnreachable = std::numeric_limits<std::size_t>::max();
  std::vector<std::array<std::size_t, 2>> cost(n, {kUnreachable, kUnreachable}), from(n, {none, none});
  cost[0][kept] = 0;
  for (std::size_t i = 1; i < n; ++i)
    for (std::size_t s : {turned, kept}) {
      if (!option[i][s]) continue;
      for (std::size_t p : {turned, kept}) {
        if (cost[i - 1][p] == kUnreachable) continue;
        const std::size_t c = cost[i - 1][p] + (s == kept);
        if (c >= cost[i][s]) continue;
        if (!(p == kept && s == kept) && !segment_valid(v, *option[i - 1][p], shortest_turn(*option[i - 1][p], *option[i][s]))) continue;
        cost[i][s] = c, from[i][s] = p;
      }
    }
  std::vector<PhiConfig> out(n);
  for (std::size_t i = n, s = kept; i-- > 0;) {
    out[i] = *option[i][s];
    s = from[i][s];
  }
  return unwrap(out);
}

}  // namespace footlab::planners::continuous
