#pragma once
// Shrunk obstacles for the visibility graph (§6.1, [de Berg et al., 2000] ch. 15 adapted):
// P'(ρ) = { c in P : dist(c, ∂P) >= ρ }. Its boundary is made of offset edges and arcs of radius
// ρ about the reflex vertices; the arcs are concave seen from the free side, so a shortest path
// of the disk centre only bends at the sharp ("convex") corners of P'(ρ). This floating-point
// representation proposes paths; footlab checks every reported path exactly (flea_check.hpp).
#include <vector>

#include "geometry/environment.hpp"
#include "geometry/vec2.hpp"

namespace footlab::geometry {

// A sharp corner of P'(ρ) with the two unit tangents of its boundary leaving it: the region
// lies in the wedge between them (its angle is below π).
struct ShrunkCorner {
  Vec2 point;
  Vec2 tangent_a, tangent_b;
};

struct ShrunkObstacle {
  const Polygon* polygon = nullptr;
  double radius = 0;
  std::vector<ShrunkCorner> corners;  // empty iff P'(ρ) is empty
  Vec2 lo, hi;                        // bounding box of the corners, which bounds P'(ρ)
};

// Sharp corners: points at distance exactly ρ from two boundary features (edge offset lines
// within their edge's normal band, circles about vertices) and at least ρ from all others.
ShrunkObstacle shrink(const Polygon& polygon, double radius);

// Distance from p to the boundary of the polygon (floating point).
double boundary_distance(const Polygon& polygon, Vec2 p);
bool inside_polygon(const Polygon& polygon, Vec2 p);  // closed, floating point

// True iff the segment [a, b] avoids the interior of P'(ρ) (touching its boundary is allowed):
// every point of [a, b] inside P is within ρ of some edge, tested per edge as an interval of
// the segment's parameter (the ρ-neighbourhood of an edge is a convex stadium).
bool segment_clear(const ShrunkObstacle& obstacle, Vec2 a, Vec2 b);

// The corner's boundary allows a shortest path through it along direction u (unit): both
// tangents on the same side of the line (a reduced visibility graph keeps only such edges).
bool tangent_at(const ShrunkCorner& corner, Vec2 u);

}  // namespace footlab::geometry
