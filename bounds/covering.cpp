#include "bounds/covering.hpp"

#include <cmath>
#include <limits>

#include "support/error.hpp"

namespace footlab::bounds {

std::string to_string(Convention c) { return c == Convention::half ? "half" : "full"; }

Convention parse_convention(const std::string& text, const std::string& where) {
  if (text == "half") return Convention::half;
  if (text == "full") return Convention::full;
  throw InputError(where, "unknown covering convention '" + text + "' (expected half or full)");
}

double CoveringProblem::offset(double range, std::int64_t n) const {
  const double spacing = range / static_cast<double>(n);
  return convention == Convention::half ? spacing / 2 : spacing;
}

double CoveringProblem::margin(const GridShape& g) const {
  return hausdorff_bound_value(model, offset(space.x_range, g.nx), offset(space.y_range, g.ny),
                               offset(space.theta_range, g.ntheta));
}

namespace {

void consider(const CoveringProblem& problem, const GridShape& g, CoveringResult& r) {
  ++r.shapes_evaluated;
  const double m = problem.margin(g);
  if (!std::isfinite(m)) return;
  // Ties go to the shape with fewer points, then to the first found (deterministic).
  if (!r.found || m < r.margin || (m == r.margin && g.points() < r.shape.points())) {
    r.found = true;
    r.margin = m;
    r.shape = g;
  }
}

void check_budget(std::int64_t budget) {
  if (budget < 1) throw InputError("--points", "the number of points must be at least 1, not " + std::to_string(budget));
}

}  // namespace

// The smallest n in [lo, hi] with pred(n) true, for pred monotone (false...false true...true);
// hi + 1 if none.
template <class Pred>
std::int64_t first_true(std::int64_t lo, std::int64_t hi, Pred pred) {
  std::int64_t a = lo, b = hi + 1;
  while (a < b) {
    const std::int64_t mid = a + (b - a) / 2;
    if (pred(mid)) b = mid;
    else a = mid + 1;
  }
  return a;
}

CoveringResult best_covering(const CoveringProblem& problem, std::int64_t budget) {
  check_budget(budget);
  CoveringResult r;
  r.budget = budget;
  const InputSpace& s = problem.space;
  auto bound = [&](double dx, double dy, double dtheta) {
    return hausdorff_bound_value(problem.model, dx, dy, dtheta);
  };
  auto dy_of = [&](std::int64_t ny) { return problem.offset(s.y_range, ny); };
  auto dtheta_of = [&](std::int64_t nt) { return problem.offset(s.theta_range, nt); };
  // Every bound below is a lower bound on the margin of a set of shapes, by the monotonicity of
  // (4.55) in each offset; a set whose lower bound is not below the best margin is skipped.
  for (std::int64_t a = 1; a <= budget;) {
    const std::int64_t rest = budget / a;   // room left for n_y n_theta
    const std::int64_t nx = budget / rest;  // the largest n_x leaving that room
    a = nx + 1;
    if (r.found) {
      // Any shape with n_y n_theta <= rest has margin >= max(B(0, dy, 0), B(0, 0, dtheta(rest / n_y)));
      // the minimum over n_y is at the crossing of the decreasing and the increasing part. It
      // grows as rest shrinks, i.e. for every later n_x: stop.
      const std::int64_t cross = first_true(1, rest, [&](std::int64_t ny) {
        return bound(0, 0, dtheta_of(rest / ny)) >= bound(0, dy_of(ny), 0);
      });
      double lower = INFINITY;
      for (std::int64_t ny : {cross - 1, cross})
        if (ny >= 1 && ny <= rest)
          lower = std::min(lower, std::max(bound(0, dy_of(ny), 0), bound(0, 0, dtheta_of(rest / ny))));
      if (lower >= r.margin) break;
    }
    const double dx = problem.offset(s.x_range, nx);
    std::int64_t ny_lo = 1, ny_hi = rest;
    if (r.found) {
      if (bound(dx, 0, 0) >= r.margin) continue;
      // n_y below ny_lo: dy alone is too large; above ny_hi: n_theta is too small.
      ny_lo = first_true(1, rest, [&](std::int64_t ny) { return bound(dx, dy_of(ny), 0) < r.margin; });
      ny_hi = first_true(1, rest, [&](std::int64_t ny) { return bound(dx, 0, dtheta_of(rest / ny)) >= r.margin; }) - 1;
    }
    for (std::int64_t b = ny_lo; b <= ny_hi;) {
      const std::int64_t ntheta = rest / b;
      const std::int64_t ny = rest / ntheta;  // the largest n_y leaving room for ntheta
      b = ny + 1;
      consider(problem, GridShape{nx, ny, ntheta}, r);
    }
  }
  return r;
}

CoveringResult best_covering_brute_force(const CoveringProblem& problem, std::int64_t budget) {
  check_budget(budget);
  CoveringResult r;
  r.budget = budget;
  for (std::int64_t nx = 1; nx <= budget; ++nx)
    for (std::int64_t ny = 1; nx * ny <= budget; ++ny)
      for (std::int64_t nt = 1; nx * ny * nt <= budget; ++nt) consider(problem, GridShape{nx, ny, nt}, r);
  return r;
}

MarginResult fewest_points(const CoveringProblem& problem, double margin, std::int64_t max_points) {
  if (!(std::isfinite(margin) && margin > 0))
    throw InputError("--margins", "a margin must be a positive number of metres");
  MarginResult m;
  m.margin = margin;
  auto reaches = [&](std::int64_t n) {
    const CoveringResult c = best_covering(problem, n);
    return c.found && c.margin <= margin;
  };
  // Exponential search for a budget that reaches the margin, then bisection.
  std::int64_t lo = 0, hi = 1;  // invariant: lo does not reach it (0 never does)
  while (!reaches(hi)) {
    if (hi >= max_points) return m;
    lo = hi;
    hi = std::min(max_points, hi * 2);
  }
  while (hi - lo > 1) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    (reaches(mid) ? hi : lo) = mid;
  }
  m.found = true;
  m.points = hi;
  m.covering = best_covering(problem, hi);
  return m;
}

}  // namespace footlab::bounds
