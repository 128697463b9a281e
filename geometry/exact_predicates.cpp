#include "geometry/exact_predicates.hpp"

namespace footlab::geometry {

int orientation(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c) {
  Rational d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(d);
}

Rational squared_distance(const RationalPoint& a, const RationalPoint& b) {
  Rational dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

Rational squared_distance_to_segment(const RationalPoint& p, const RationalPoint& a,
                                     const RationalPoint& b) {
  Rational ux = b.x - a.x, uy = b.y - a.y;
  Rational len2 = ux * ux + uy * uy;
  Rational t = (p.x - a.x) * ux + (p.y - a.y) * uy;
  if (len2 == 0 || t <= 0) return squared_distance(p, a);
  if (t >= len2) return squared_distance(p, b);
  Rational c = ux * (p.y - a.y) - uy * (p.x - a.x);
  return c * c / len2;
}

namespace {
bool on_segment(const RationalPoint& p, const RationalPoint& a, const RationalPoint& b) {
  if (orientation(a, b, p) != 0) return false;
  return cmp(p.x, std::min(a.x, b.x)) >= 0 && cmp(p.x, std::max(a.x, b.x)) <= 0 &&
         cmp(p.y, std::min(a.y, b.y)) >= 0 && cmp(p.y, std::max(a.y, b.y)) <= 0;
}
}  // namespace

Side locate(const RationalPoint& p, const std::vector<RationalPoint>& polygon) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto& a = polygon[j];
    const auto& b = polygon[i];
    if (on_segment(p, a, b)) return Side::boundary;
    // Crossing number with the half-open rule on y.
    bool a_above = a.y > p.y, b_above = b.y > p.y;
    if (a_above != b_above) {
      int o = orientation(a, b, p);
      if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
    }
  }
  return inside ? Side::inside : Side::outside;
}

namespace {
bool outside_box(const Polygon& poly, const RationalPoint& p, double margin) {
  double x = to_double(p.x), y = to_double(p.y);
  return x < poly.lo.x - margin || x > poly.hi.x + margin || y < poly.lo.y - margin ||
         y > poly.hi.y + margin;
}
}  // namespace

bool point_free(const Environment& env, const RationalPoint& p) {
  for (const auto& poly : env.polygons) {
    if (outside_box(poly, p, 1e-9 * (1 + std::abs(poly.hi.x) + std::abs(poly.hi.y)))) continue;
    if (locate(p, poly.exact) != Side::outside) return false;
  }
  return true;
}

Rational squared_distance_to_boundary(const RationalPoint& p, const std::vector<RationalPoint>& polygon) {
  Rational best = squared_distance_to_segment(p, polygon.back(), polygon.front());
  for (size_t i = 0; i + 1 < polygon.size(); ++i) {
    Rational d = squared_distance_to_segment(p, polygon[i], polygon[i + 1]);
    if (d < best) best = d;
  }
  return best;
}

bool disk_free(const Environment& env, const RationalPoint& centre, const Rational& radius_sq) {
  double margin = std::sqrt(to_double(radius_sq)) * 1.001 + 1e-9;
  for (const auto& poly : env.polygons) {
    if (outside_box(poly, centre, margin)) continue;
    if (locate(centre, poly.exact) != Side::outside) return false;
    if (squared_distance_to_boundary(centre, poly.exact) <= radius_sq) return false;
  }
  return true;
}

bool disk_in_strong_collision(const Environment& env, const RationalPoint& centre,
                              const Rational& radius_sq) {
  for (const auto& poly : env.polygons) {
    if (outside_box(poly, centre, 1e-9)) continue;
    if (locate(centre, poly.exact) == Side::outside) continue;
    if (squared_distance_to_boundary(centre, poly.exact) >= radius_sq) return true;
  }
  return false;
}

}  // namespace footlab::geometry
