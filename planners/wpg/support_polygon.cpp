#include "planners/wpg/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace footlab::planners::wpg {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain; collinear points dropped.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double u = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + u * d - p).norm();
}

}  // namespace

std::vector<Eigen::Vector2d> support_polygon(const robot::Robot& robot, const State& s) {
  const double L = robot.legs.foot_length / 2, W = robot.legs.foot_width / 2;
  std::vector<Eigen::Vector2d> corners;
  for (const Eigen::Vector4d& f : s.foot) {
    if (std::abs(f[2]) > 1e-9) continue;  // in the air
    const double c = std::cos(f[3]), sn = std::sin(f[3]);
    for (auto [u, v] : {std::pair{L, W}, {-L, W}, {-L, -W}, {L, -W}})
      corners.emplace_back(f[0] + c * u - sn * v, f[1] + sn * u + c * v);
  }
  return convex_hull(std::move(corners));
}

double signed_distance_inside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  if (poly.size() < 3) return -std::numeric_limits<double>::infinity();
  double inside = std::numeric_limits<double>::infinity(), outside = std::numeric_limits<double>::infinity();
  bool is_inside = true;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double side = cross(a, b, p) / (b - a).norm();  // distance to the edge's line, + on the left
    is_inside = is_inside && side >= 0;
    inside = std::min(inside, side);
    outside = std::min(outside, segment_distance(a, b, p));
  }
  return is_inside ? inside : -outside;
}

double zmp_support_margin(const robot::Robot& robot, const State& s) {
  return signed_distance_inside(support_polygon(robot, s), s.zmp);
}

SupportMargin min_zmp_support_margin(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end) {
  if (t_end < 0) t_end = seq.duration();
  const double dt = robot.gait.sample_dt;
  SupportMargin m{std::numeric_limits<double>::infinity(), t_begin};
  auto visit = [&](double t) {
    const double d = zmp_support_margin(robot, seq.at(t));
    if (d < m.min_margin) m = {d, t};
  };
  for (double i = std::ceil(t_begin / dt - 1e-9); i * dt <= t_end + 1e-12; ++i) visit(i * dt);
  visit(t_end);
  return m;
}

}  // namespace footlab::planners::wpg
