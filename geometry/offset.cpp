// The only translation unit that includes CGAL's Minkowski-sum / circle-segment headers.
#include "geometry/offset.hpp"

#include <cmath>
#include <list>

// GCC 12 reports a false -Wmaybe-uninitialized inside CGAL's Polygon_2 algorithms when they are
// inlined here (the polygon is fully built before its orientation is asked).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <CGAL/Gps_circle_segment_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/approximated_offset_2.h>
#include <CGAL/mpq_class.h>

#include "support/error.hpp"

namespace footlab::geometry {

namespace {
using Kernel = CGAL::Simple_cartesian<mpq_class>;
using Traits = CGAL::Gps_circle_segment_traits_2<Kernel>;
using OffsetPolygon = Traits::Polygon_2;

double boundary_distance(Vec2 p, const std::vector<Vec2>& poly) {
  double best = 1e300;
  for (size_t i = 0; i < poly.size(); ++i) {
    Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    Vec2 u = b - a;
    double t = std::clamp(dot(p - a, u) / dot(u, u), 0.0, 1.0);
    best = std::min(best, distance(p, a + t * u));
  }
  return best;
}
}  // namespace

std::vector<InsetComponent> cgal_inset(const std::vector<RationalPoint>& polygon,
                                       const Rational& radius, double eps) {
  ensure(radius > 0, "cgal_inset: radius must be positive");
  std::vector<Kernel::Point_2> points;
  std::vector<Vec2> poly_d;
  for (const auto& p : polygon) {
    points.emplace_back(p.x, p.y);
    poly_d.push_back({to_double(p.x), to_double(p.y)});
  }
  CGAL::Polygon_2<Kernel> pgn(points.begin(), points.end());
  ensure(pgn.is_simple(), "cgal_inset: the polygon is not simple");
  if (pgn.orientation() == CGAL::CLOCKWISE) pgn.reverse_orientation();
  std::list<OffsetPolygon> insets;
  CGAL::approximated_inset_2(pgn, Kernel::FT(radius), eps, std::back_inserter(insets));
  const double r = to_double(radius);
  std::vector<InsetComponent> result;
  for (const auto& inset : insets) {
    InsetComponent component;
    for (auto it = inset.curves_begin(); it != inset.curves_end(); ++it) {
      InsetCurve c;
      c.source = {CGAL::to_double(it->source().x()), CGAL::to_double(it->source().y())};
      c.target = {CGAL::to_double(it->target().x()), CGAL::to_double(it->target().y())};
      if (it->is_circular()) {
        const auto& circle = it->supporting_circle();
        c.circular = true;
        c.centre = {CGAL::to_double(circle.center().x()), CGAL::to_double(circle.center().y())};
        c.radius = std::sqrt(CGAL::to_double(circle.squared_radius()));
        c.counter_clockwise = it->orientation() == CGAL::COUNTERCLOCKWISE;
      }
      // Guard: CGAL's reported failure cases of the approximated offset show up as curves
      // off the offset curve; every endpoint must lie at distance r (within the
      // approximation bound) from the boundary.
      for (Vec2 p : {c.source, c.target}) {
        double d = boundary_distance(p, poly_d);
        ensure(std::abs(d - r) <= 100 * eps + 1e-9 * (1 + r),
               [&] {
                 return "cgal_inset: CGAL returned a curve endpoint at distance " + std::to_string(d) +
                        " from the boundary, expected " + std::to_string(r);
               });
      }
      component.push_back(c);
    }
    if (!component.empty()) result.push_back(std::move(component));
  }
  return result;
}

double inset_area(const InsetComponent& component) {
  double area2 = 0;
  for (const auto& c : component) {
    area2 += cross(c.source, c.target);
    if (c.circular) {
      // The circular segment between the chord and the arc: r²/2 (φ - sin φ), signed by the
      // arc's direction (counter-clockwise arcs add area on a counter-clockwise boundary).
      double a0 = std::atan2(c.source.y - c.centre.y, c.source.x - c.centre.x);
      double a1 = std::atan2(c.target.y - c.centre.y, c.target.x - c.centre.x);
      double phi = c.counter_clockwise ? a1 - a0 : a0 - a1;
      while (phi < 0) phi += 2 * M_PI;
      double segment = 0.5 * c.radius * c.radius * (phi - std::sin(phi));
      area2 += 2 * (c.counter_clockwise ? segment : -segment);
    }
  }
  return std::abs(area2) / 2;
}

}  // namespace footlab::geometry
