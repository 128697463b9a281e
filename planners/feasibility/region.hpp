#pragma once
// The linear feasibility region of Fig. 3.7 (§3.5.2): a convex polygon R of landing positions
// (x, y) of the swing foot relative to the stable foot, symmetric about the y-axis, written as
// A (x, y) <= b, such that every step that starts at a point of R and lands at a point of R is
// feasible: the walk can go on whatever the previous step was (the form an MPC generator such
// as Herdt et al. 2010 takes).
//
// Construction (the thesis shows it only as a figure): the polygons are symmetric trapezoids
// (+-w0, y0), (+-w1, y1) on a grid of `grid` metres; the largest one by area is kept such that,
// grown by `margin` on every side, (i) the approximation is positive on every pair of points of
// a lattice of it and (ii) no negative training sample has both its start and its landing in
// it ("inside a zone defined by positive samples", Fig. 3.7).
#include <vector>

#include <Eigen/Core>

#include "planners/approx/compiled.hpp"
#include "support/json.hpp"
#include "support/rng.hpp"

namespace footlab::planners::feasibility {

struct Region {
  std::vector<Eigen::Vector2d> vertices;  // counter-clockwise
  std::vector<Eigen::Vector2d> normals;   // rows of A (unit outward normals), one per edge
  std::vector<double> offsets;            // b
  bool contains(const Eigen::Vector2d& p) const;  // A p <= b
  double area() const;
  Eigen::Vector2d uniform_point(support::Rng& rng) const;  // rejection in the bounding box
  support::Json to_json() const;  // {"A": [[a_x, a_y], ...], "b": [...], "vertices": ...}
};
Region region_from_vertices(std::vector<Eigen::Vector2d> ccw_vertices);
Region read_region(const std::string& path);  // InputError naming the file and field

struct RegionSearch {
  double grid = 0.01;    // m: the trapezoids' coordinates
  double margin = 0.01;  // m: the growth under which the conditions must hold
  int lattice = 7;       // lattice points per side of the tested polygon (pairs: lattice^4)
};

struct RegionResult {
  Region region;
  std::size_t candidates_tested = 0;
  bool found = false;
};

RegionResult find_region(const approx::CompiledApproximation& approximation, const RegionSearch& search = {});

}  // namespace footlab::planners::feasibility
