#pragma once
// CGAL's exact kernel (Cartesian over GMP rationals) behind a CGAL-free interface: simplicity and pairwise
// disjointness of rational polygons, decided exactly.
#include <optional>
#include <string>
#include <vector>

#include "geometry/rational.hpp"

namespace footlab::geometry {

// Empty if the polygon is simple; otherwise a sentence saying why not.
std::optional<std::string> why_not_simple(const std::vector<RationalPoint>& polygon);
// True iff the two closed polygonal regions share a point (boundaries meet or one contains
// the other).
bool polygons_meet(const std::vector<RationalPoint>& a, const std::vector<RationalPoint>& b);

}  // namespace footlab::geometry
