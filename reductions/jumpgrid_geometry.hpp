#pragma once
// Exact integer predicates for the jump-grid instances of §2.4: lattice points, simple
// polygons, closed point-in-polygon, and pairwise disjointness with no shared point. Every
// coordinate is a 64-bit integer with |c| < 2^63 - 1 (one unit left for the solver's margin);
// a difference has at most 64 bits of magnitude, so each product of an orientation determinant
// is exact in unsigned 128 bits and the determinant's sign is decided by comparing them:
// no rounding anywhere.
#include <cstdint>
#include <vector>

namespace footlab::reductions {

struct LatticePoint {
  std::int64_t x = 0, y = 0;
  friend bool operator==(const LatticePoint&, const LatticePoint&) = default;
};

using LatticePolygon = std::vector<LatticePoint>;

// Coordinates must satisfy |c| < kCoordinateLimit (= 2^63 - 1).
inline constexpr std::int64_t kCoordinateLimit = INT64_MAX;

// Sign of the cross product (b - a) x (c - a): +1 counter-clockwise, -1 clockwise, 0 collinear.
int orientation(const LatticePoint& a, const LatticePoint& b, const LatticePoint& c);

// The closed segments [a, b] and [c, d] share at least one point.
bool segments_intersect(const LatticePoint& a, const LatticePoint& b, const LatticePoint& c, const LatticePoint& d);

// p lies on the closed segment [a, b].
bool on_segment(const LatticePoint& p, const LatticePoint& a, const LatticePoint& b);

// p lies inside or on the boundary of the polygon (its closed region); the thesis counts
// the boundary as a collision (§2.4).
bool in_closed_polygon(const LatticePoint& p, const LatticePolygon& polygon);

// At least 3 vertices, no repeated consecutive vertex, no zero-area polygon, and no two edges
// sharing a point other than the common vertex of consecutive edges.
bool is_simple_polygon(const LatticePolygon& polygon);

// The closed regions of two simple polygons share no point (neither boundaries meet nor one
// contains the other).
bool closed_polygons_disjoint(const LatticePolygon& a, const LatticePolygon& b);

// Index pairs (i, j), i < j, of polygons whose closed regions share a point; pairs are found
// with a sweep over bounding boxes, so disjoint layouts cost about n log n tests.
std::vector<std::pair<std::size_t, std::size_t>> intersecting_polygon_pairs(const std::vector<LatticePolygon>& polygons,
                                                                            std::size_t max_pairs = 1);

}  // namespace footlab::reductions
