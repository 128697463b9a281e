#include "planners/continuous/obstacles.hpp"

#include <algorithm>
#include <cmath>

namespace footlab::planners::continuous {

std::vector<Vec2> Rect::corners() const {
  const Vec2 u = rotate({half_x, 0}, yaw), v = rotate({0, half_y}, yaw);
  return {centre - u - v, centre + u - v, centre + u + v, centre - u + v};
}

OrientedRect::OrientedRect(Vec2 c, Vec2 dir, double hx, double hy) : centre(c), u(dir), v(geometry::perp_left(dir)), half_x(hx), half_y(hy) {}
OrientedRect::OrientedRect(const Rect& r) : OrientedRect(r.centre, {std::cos(r.yaw), std::sin(r.yaw)}, r.half_x, r.half_y) {}

std::array<Vec2, 4> OrientedRect::corners() const {
  const Vec2 a = half_x * u, b = half_y * v;
  return {centre - a - b, centre + a - b, centre + a + b, centre - a + b};
}

namespace {
// Projections of the rectangle on a unit axis.
std::pair<double, double> project(const OrientedRect& r, Vec2 axis) {
  const double c = dot(r.centre, axis);
  const double e = r.half_x * std::abs(dot(r.u, axis)) + r.half_y * std::abs(dot(r.v, axis));
  return {c - e, c + e};
}

bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](Vec2 p, Vec2 q, Vec2 x) {
    return std::min(p.x, q.x) <= x.x && x.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= x.y && x.y <= std::max(p.y, q.y);
  };
  return (d1 == 0 && on(a, b, c)) || (d2 == 0 && on(a, b, d)) || (d3 == 0 && on(c, d, a)) || (d4 == 0 && on(c, d, b));
}

bool inside_polygon(const std::vector<Vec2>& poly, Vec2 p) {  // even-odd rule
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

bool inside_rect(const OrientedRect& r, Vec2 p) {
  const Vec2 q = p - r.centre;
  return std::abs(dot(q, r.u)) <= r.half_x && std::abs(dot(q, r.v)) <= r.half_y;
}
}  // namespace

bool rects_overlap(const OrientedRect& a, const OrientedRect& b) {
  for (const Vec2 axis : {a.u, a.v, b.u, b.v}) {
    const auto [a0, a1] = project(a, axis);
    const auto [b0, b1] = project(b, axis);
    if (a1 < b0 || b1 < a0) return false;
  }
  return true;
}

bool rect_meets_polygon(const OrientedRect& r, const std::vector<Vec2>& poly) {
  const std::array<Vec2, 4> c = r.corners();
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0, k = poly.size() - 1; j < poly.size(); k = j++)
      if (segments_meet(c[i], c[(i + 1) % 4], poly[k], poly[j])) return true;
  return inside_polygon(poly, c[0]) || inside_rect(r, poly[0]);
}

bool rect_inside_bounds(const OrientedRect& r, const Obstacles& o) {
  for (const Vec2& p : r.corners())
    if (p.x < o.xmin || p.x > o.xmax || p.y < o.ymin || p.y > o.ymax) return false;
  return true;
}

Rect footprint(const ObstacleBox& box) {
  return {{box.centre.x(), box.centre.y()}, box.yaw, box.size.x() / 2, box.size.y() / 2};
}

}  // namespace footlab::planners::continuous
