#pragma once
// Table 4.1 (§4.3.5): covering the input space of the half-steps by a regular grid so that the
// swept volume of any input lies within a margin of the swept volume of its nearest grid point.
//
// Conventions (the thesis does not state them; both are offered):
//   the range [lo, hi] of a coordinate is cut into n cells of spacing h = (hi - lo)/n;
//   `half`: the grid points are the cell centres, so every input is within h/2 of one;
//   `full`: the nearest-neighbour offset is taken as a full spacing h (a grid through the cell
//   corners, or the thesis counting offsets between neighbours).
// The margin of a shape (n_x, n_y, n_theta) is the bound (4.55) at the three worst offsets at
// once: (4.55) is non-decreasing in each of |dx|, |dy|, |dtheta|.
#include <cstdint>
#include <string>

#include "bounds/hausdorff_bound.hpp"

namespace footlab::bounds {

enum class Convention { half, full };
std::string to_string(Convention c);
Convention parse_convention(const std::string& text, const std::string& where);

// The input space of §4.3.5: SF_x(0) in [-0.30, 0.30] m, SF_y(0) in [-0.30, 0] m,
// SF_theta(0) in [-pi/6, pi/6].
struct InputSpace {
  double x_range = 0.60;
  double y_range = 0.30;
  double theta_range = kPi / 3;
};

struct GridShape {
  std::int64_t nx = 0, ny = 0, ntheta = 0;
  std::int64_t points() const { return nx * ny * ntheta; }
};

struct CoveringProblem {
  CoveringProblem(const Parameters& p, Variant v, Convention c, InputSpace s = {})
      : model(p, v), convention(c), space(s) {}
  LegBoundModel model;
  Convention convention;
  InputSpace space;

  // Worst nearest-neighbour offsets of a shape and the margin they give (+inf if invalid).
  double offset(double range, std::int64_t n) const;
  double margin(const GridShape& g) const;
};

struct CoveringResult {
  std::int64_t budget = 0;  // the number of points allowed
  bool found = false;       // false: no shape within the budget satisfies the proof's assumptions
  GridShape shape;          // the shape of smallest margin, n_x n_y n_theta <= budget
  double margin = 0;        // metres
  std::int64_t shapes_evaluated = 0;
};

// The shape with at most `budget` points whose margin is smallest. Exact: for a fixed n_x, only
// the largest n_x with the same floor(budget / n_x) can be optimal (more cells in x, the same
// room left), and likewise for n_y given M = floor(budget / n_x), with n_theta = floor(M / n_y);
// so O(budget^(3/4)) shapes are evaluated instead of O(budget log budget).
CoveringResult best_covering(const CoveringProblem& problem, std::int64_t budget);

// Every shape with n_x n_y n_theta <= budget (the reference the tests compare against).
CoveringResult best_covering_brute_force(const CoveringProblem& problem, std::int64_t budget);

struct MarginResult {
  double margin = 0;         // the margin asked for (metres)
  bool found = false;        // false: not reachable within max_points
  std::int64_t points = 0;   // the fewest grid points (a budget) whose best shape reaches it
  CoveringResult covering;   // best_covering(points)
};

// The fewest points whose best shape has margin <= `margin` (best_covering is monotone in the
// budget, so a bisection over the budget is exact).
MarginResult fewest_points(const CoveringProblem& problem, double margin, std::int64_t max_points);

}  // namespace footlab::bounds
