#pragma once
// A rectangle of fixed orientation whose centre slides along a line, C(s) = c0 + s·e: the values
// of s at which it meets a convex polygon, or lies inside the floor's bounds, as closed intervals
// (separating axes: for two convex sets these axes decide exactly). The validity checker uses
// them to search a part of Φ for a free lower-box pose along whole lines (validity.cpp) instead of
// at isolated points only.
#include <optional>
#include <vector>

#include "planners/continuous/obstacles.hpp"

namespace footlab::planners::continuous {

struct SlidingRect {
  Vec2 c0, e;  // the centre at s = 0 and its motion per unit of s
  Vec2 u, v;   // the rectangle's axes (unit, v = u turned by 90°)
  double half_x = 0, half_y = 0;
};

struct Interval {
  double lo = 0, hi = -1;
  bool empty() const { return lo > hi; }
};

// A convex polygon with its outward edge normals, centre and reach (largest distance from the
// centre to a vertex), for the broad phase.
struct ConvexPolygon {
  std::vector<Vec2> vertices, normals;
  Vec2 centre;
  double reach = 0;
};
ConvexPolygon convex_polygon(const OrientedRect& r);
// The convex hull of a simple polygon: it contains the polygon, so a rectangle that misses the
// hull misses the polygon (conservative for a non-convex hole).
ConvexPolygon convex_hull(const std::vector<Vec2>& points);

// The s at which the rectangle meets the polygon (touching counts), empty if it never does.
Interval meeting_interval(const SlidingRect& r, const ConvexPolygon& p);
// The s at which the rectangle lies inside the floor's bounds (touching them counts as inside).
Interval inside_bounds_interval(const SlidingRect& r, const Obstacles& o);
// The midpoint of the longest open part of `range` outside every blocked interval, if any.
// Reorders `blocked`.
std::optional<double> longest_free_midpoint(Interval range, std::vector<Interval>& blocked);

}  // namespace footlab::planners::continuous
