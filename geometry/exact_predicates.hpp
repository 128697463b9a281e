#pragma once
// Exact predicates on rational points and polygons (GMP, no tolerance): orientation,
// point-in-polygon, squared distances to segments. These decide every yes/no answer that
// footlab reports about the plane; floating point only proposes candidates.
#include <vector>

#include "geometry/environment.hpp"
#include "geometry/rational.hpp"

namespace footlab::geometry {

int orientation(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c);  // -1, 0, 1
Rational squared_distance(const RationalPoint& a, const RationalPoint& b);
Rational squared_distance_to_segment(const RationalPoint& p, const RationalPoint& a,
                                     const RationalPoint& b);
enum class Side { inside, boundary, outside };
Side locate(const RationalPoint& p, const std::vector<RationalPoint>& polygon);
// True iff p lies strictly outside every obstacle (the flea may land there).
bool point_free(const Environment& env, const RationalPoint& p);
// Squared distance from p to the boundary of the polygon.
Rational squared_distance_to_boundary(const RationalPoint& p, const std::vector<RationalPoint>& polygon);
// True iff the closed disk (centre, sqrt(radius_sq)) meets no obstacle, boundary included
// (a collision-free foot of §6.2).
bool disk_free(const Environment& env, const RationalPoint& centre, const Rational& radius_sq);
// Strong collision of a disk (Def. 6.1.1): the closed disk is covered by the obstacles. The
// obstacles being closed and pairwise disjoint, that means covered by one of them, i.e. the
// centre in the polygon and at distance >= radius from its boundary.
bool disk_in_strong_collision(const Environment& env, const RationalPoint& centre,
                              const Rational& radius_sq);
inline RationalPoint exact(Vec2 p) { return {rational_from_double(p.x), rational_from_double(p.y)}; }

}  // namespace footlab::geometry
