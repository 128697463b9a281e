// The sole against the holes and the floor's bounds, decided exactly on the doubles given:
// Shewchuk's error bound for orient2d in floating point, GMP rationals when it cannot decide.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/exact_predicates.hpp"
#include "planners/scene/scene.hpp"

namespace footlab::planners::scene {

namespace {

using V = Eigen::Vector2d;

// Sign of the orientation of (a, b, c): 1 counter-clockwise, -1 clockwise, 0 collinear. The
// floating-point value is trusted when its magnitude exceeds the bound of Shewchuk (1997),
// ccwerrboundA = (3 + 16 eps) eps; otherwise the exact rational predicate decides.
int orientation(const V& a, const V& b, const V& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  constexpr double eps = 1.1102230246251565e-16;  // 2^-53
  constexpr double bound = (3.0 + 16.0 * eps) * eps;
  if (std::abs(det) > bound * (std::abs(left) + std::abs(right))) return det > 0 ? 1 : -1;
  auto exact = [](const V& p) { return geometry::exact(geometry::Vec2{p.x(), p.y()}); };
  return geometry::orientation(exact(a), exact(b), exact(c));
}

// p on the closed segment [a, b], given that a, b, p are collinear (comparisons are exact).
bool on_segment(const V& a, const V& b, const V& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

// The closed segments [a, b] and [c, d] share a point.
bool segments_meet(const V& a, const V& b, const V& c, const V& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

// p strictly inside the polygon, for p on no edge (crossings of the ray towards +x).
template <class Polygon>
bool inside(const Polygon& polygon, const V& p) {
  bool in = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const V& a = polygon[j];
    const V& b = polygon[i];
    if ((a.y() > p.y()) == (b.y() > p.y())) continue;
    const int o = orientation(a, b, p);
    if (b.y() > a.y() ? o > 0 : o < 0) in = !in;
  }
  return in;
}

template <class A, class B>
bool polygons_meet(const A& a, const B& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segments_meet(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  // No boundaries meet: either one contains the other or they are disjoint.
  return inside(b, a[0]) || inside(a, b[0]);
}

}  // namespace

std::array<Eigen::Vector2d, 4> sole_outline(const robot::Robot& robot, const Footprint& foot) {
  const double yaw = foot.theta_deg * std::numbers::pi / 180;
  const V u{std::cos(yaw), std::sin(yaw)}, v{-u.y(), u.x()};
  const double hl = robot.legs.foot_length / 2, hw = robot.legs.foot_width / 2;
  const V c{foot.x, foot.y};
  return {c - hl * u - hw * v, c + hl * u - hw * v, c + hl * u + hw * v, c - hl * u + hw * v};
}

bool sole_meets_holes(const Scene& scene, const std::array<Eigen::Vector2d, 4>& sole) {
  V lo = sole[0], hi = sole[0];
  for (const V& p : sole) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (const Hole& hole : scene.holes) {
    V hlo = hole.vertices[0], hhi = hole.vertices[0];
    for (const V& p : hole.vertices) hlo = hlo.cwiseMin(p), hhi = hhi.cwiseMax(p);
    if (hi.x() < hlo.x() || hhi.x() < lo.x() || hi.y() < hlo.y() || hhi.y() < lo.y()) continue;  // exact
    if (polygons_meet(sole, hole.vertices)) return true;
  }
  return false;
}

bool sole_inside_bounds(const Scene& scene, const std::array<Eigen::Vector2d, 4>& sole) {
  return std::all_of(sole.begin(), sole.end(), [&](const V& p) { return scene.bounds.contains(p.x(), p.y()); });
}

std::array<Eigen::Vector2d, 4> foot_outline(const robot::Robot& robot, const Footprint& foot, double margin) {
  const double yaw = foot.theta_deg * std::numbers::pi / 180;
  const V u{std::cos(yaw), std::sin(yaw)}, v{-u.y(), u.x()};
  const robot::Box& box = robot.foot_box;
  const double hl = box.size.x() / 2 + margin, hw = box.size.y() / 2 + margin;
  const V c = V{foot.x, foot.y} + box.centre.x() * u + box.centre.y() * v;
  return {c - hl * u - hw * v, c + hl * u - hw * v, c + hl * u + hw * v, c - hl * u + hw * v};
}

bool foot_meets_boxes(const Scene& scene, const robot::Robot& robot, const Footprint& foot, double margin) {
  const auto outline = foot_outline(robot, foot, margin);
  const double top = robot.foot_box.centre.z() + robot.foot_box.size.z() / 2;
  for (const Box& box : scene.boxes) {
    if (box.bottom() >= top + margin) continue;  // the foot passes below it
    if (polygons_meet(outline, box.outline())) return true;
  }
  return false;
}

bool sole_free(const Scene& scene, const robot::Robot& robot, const Footprint& foot) {
  const auto sole = sole_outline(robot, foot);
  return sole_inside_bounds(scene, sole) && !sole_meets_holes(scene, sole);
}

Scene grow_boxes(Scene scene, double margin) {
  for (Box& b : scene.boxes) b.size.array() += 2 * margin;
  return scene;
}

}  // namespace footlab::planners::scene
