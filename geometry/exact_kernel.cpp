// The only translation unit of the validation code that includes CGAL's kernel headers.
#include "geometry/exact_kernel.hpp"

// GCC reports a false -Wmaybe-uninitialized inside CGAL's is_simple_2 (the traits object).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <CGAL/Polygon_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>

namespace footlab::geometry {

namespace {
// An exact kernel over GMP rationals: the input coordinates enter it without conversion.
using Kernel = CGAL::Simple_cartesian<mpq_class>;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

const Kernel::FT& to_ft(const Rational& q) { return q; }

std::vector<Point> to_points(const std::vector<RationalPoint>& polygon) {
  std::vector<Point> points;
  points.reserve(polygon.size());
  for (const auto& p : polygon) points.emplace_back(to_ft(p.x), to_ft(p.y));
  return points;
}
}  // namespace

std::optional<std::string> why_not_simple(const std::vector<RationalPoint>& polygon) {
  if (polygon.size() < 3) return "a polygon needs at least 3 vertices";
  auto points = to_points(polygon);
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i] == points[(i + 1) % points.size()])
      return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % points.size()) +
             " coincide";
  CGAL::Polygon_2<Kernel> p(points.begin(), points.end());
  if (!p.is_simple()) return "the boundary intersects itself (not a simple polygon)";
  if (p.area() == 0) return "the polygon has zero area";
  return std::nullopt;
}

bool polygons_meet(const std::vector<RationalPoint>& a, const std::vector<RationalPoint>& b) {
  auto pa = to_points(a), pb = to_points(b);
  for (size_t i = 0; i < pa.size(); ++i) {
    Segment s(pa[i], pa[(i + 1) % pa.size()]);
    auto box = s.bbox();
    for (size_t j = 0; j < pb.size(); ++j) {
      Segment t(pb[j], pb[(j + 1) % pb.size()]);
      if (!CGAL::do_overlap(box, t.bbox())) continue;
      if (CGAL::do_intersect(s, t)) return true;
    }
  }
  CGAL::Polygon_2<Kernel> qa(pa.begin(), pa.end()), qb(pb.begin(), pb.end());
  return qa.bounded_side(pb.front()) != CGAL::ON_UNBOUNDED_SIDE ||
         qb.bounded_side(pa.front()) != CGAL::ON_UNBOUNDED_SIDE;
}

}  // namespace footlab::geometry
