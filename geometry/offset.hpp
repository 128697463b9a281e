#pragma once
// The shrunk obstacle of §6.1 (top of Fig. 6.2) as CGAL computes it: the inner offset
// { p in P : dist(p, ∂P) >= r } of a simple polygon, a set of generalized polygons whose edges
// are line segments and circular arcs (Gps_circle_segment_traits_2). CGAL approximates the
// straight edges by rational segments within `eps` (approximated_inset_2); the arcs are exact
// circles of radius r about the reflex vertices. CGAL-free interface.
#include <vector>

#include "geometry/rational.hpp"
#include "geometry/vec2.hpp"

namespace footlab::geometry {

struct InsetCurve {
  bool circular = false;  // an arc of the circle (centre, radius), else a segment
  Vec2 source, target;
  Vec2 centre;
  double radius = 0;
  bool counter_clockwise = true;  // direction of the arc from source to target
};
using InsetComponent = std::vector<InsetCurve>;  // closed boundary, curves in order

// The inset components of `polygon` (counter-clockwise, simple) by `radius` > 0. An empty
// result means the polygon vanishes (every point is closer than `radius` to the boundary).
// Throws InternalError when CGAL's result fails our check (each curve endpoint at distance
// radius ± eps·100 from the boundary, inside the polygon), a guard for its reported
// failure cases.
std::vector<InsetComponent> cgal_inset(const std::vector<RationalPoint>& polygon,
                                       const Rational& radius, double eps = 1e-6);

// Area of one component (segments by the shoelace formula, arcs by their circular segments).
double inset_area(const InsetComponent& component);

}  // namespace footlab::geometry
