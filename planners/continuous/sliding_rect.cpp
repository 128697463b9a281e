#include "planners/continuous/sliding_rect.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace footlab::planners::continuous {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// {s : lo <= a + b s <= hi}
Interval solve_linear(double a, double b, double lo, double hi) {
  if (b == 0) return a >= lo && a <= hi ? Interval{-kInf, kInf} : Interval{};
  double s0 = (lo - a) / b, s1 = (hi - a) / b;
  if (s0 > s1) std::swap(s0, s1);
  return {s0, s1};
}

Interval intersect(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }

double radius_along(const SlidingRect& r, Vec2 n) { return r.half_x * std::abs(dot(n, r.u)) + r.half_y * std::abs(dot(n, r.v)); }

ConvexPolygon with_normals(std::vector<Vec2> vertices) {  // counter-clockwise
  ConvexPolygon p;
  p.vertices = std::move(vertices);
  for (const Vec2& q : p.vertices) p.centre = p.centre + q;
  p.centre = (1.0 / static_cast<double>(p.vertices.size())) * p.centre;
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    const Vec2 d = p.vertices[(i + 1) % p.vertices.size()] - p.vertices[i];
    p.normals.push_back((1 / norm(d)) * Vec2{d.y, -d.x});
    p.reach = std::max(p.reach, norm(p.vertices[i] - p.centre));
  }
  return p;
}

}  // namespace

ConvexPolygon convex_polygon(const OrientedRect& r) {
  const std::array<Vec2, 4> c = r.corners();
  return with_normals({c.begin(), c.end()});
}

ConvexPolygon convex_hull(const std::vector<Vec2>& points) {  // Andrew's monotone chain
  std::vector<Vec2> p = points;
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); hull[k++] = p[i++])
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0; hull[k++] = p[i])
    while (k >= t && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
  hull.resize(k - 1);
  return with_normals(std::move(hull));
}

Interval meeting_interval(const SlidingRect& r, const ConvexPolygon& p) {
  Interval s{-kInf, kInf};
  const auto along = [&](Vec2 n) {
    double lo = kInf, hi = -kInf;
    for (const Vec2& q : p.vertices) lo = std::min(lo, dot(n, q)), hi = std::max(hi, dot(n, q));
    const double ra = radius_along(r, n);
    s = intersect(s, solve_linear(dot(n, r.c0), dot(n, r.e), lo - ra, hi + ra));
  };
  along(r.u);
  along(r.v);
  for (const Vec2& n : p.normals) {
    if (s.empty()) break;
    along(n);
  }
  return s;
}

Interval inside_bounds_interval(const SlidingRect& r, const Obstacles& o) {
  const double ex = radius_along(r, {1, 0}), ey = radius_along(r, {0, 1});
  return intersect(solve_linear(r.c0.x, r.e.x, o.xmin + ex, o.xmax - ex), solve_linear(r.c0.y, r.e.y, o.ymin + ey, o.ymax - ey));
}

std::optional<double> longest_free_midpoint(Interval range, std::vector<Interval>& blocked) {
  if (range.empty()) return std::nullopt;
  std::sort(blocked.begin(), blocked.end(), [](Interval a, Interval b) { return a.lo < b.lo; });
  double best = 0, at = 0, from = range.lo;
  const auto gap = [&](double to) {
    if (to - from > best) best = to - from, at = (from + to) / 2;
  };
  for (const Interval& b : blocked) {
    if (b.lo >= range.hi) break;
    if (b.lo > from) gap(b.lo);
    from = std::max(from, b.hi);
  }
  if (range.hi > from) gap(range.hi);
  if (best <= 0) return std::nullopt;
  return at;
}

}  // namespace footlab::planners::continuous
