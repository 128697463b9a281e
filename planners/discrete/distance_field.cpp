#include "planners/discrete/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>

#include "support/error.hpp"

namespace footlab::planners::discrete {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The distance from p to the closed rectangle of `box` seen from above.
double distance_to_outline(const scene::Box& box, const Eigen::Vector2d& p) {
  const double yaw = box.yaw_deg * std::numbers::pi / 180;
  const Eigen::Vector2d d = p - box.centre.head<2>();
  const double u = std::cos(yaw) * d.x() + std::sin(yaw) * d.y(), v = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
  const double du = std::max(0.0, std::fabs(u) - box.size.x() / 2), dv = std::max(0.0, std::fabs(v) - box.size.y() / 2);
  return std::hypot(du, dv);
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

bool inside(const scene::Hole& hole, const Eigen::Vector2d& p) {
  bool in = false;
  const auto& v = hole.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
      in = !in;
  }
  return in;
}

double distance_to_boundary(const scene::Hole& hole, const Eigen::Vector2d& p) {
  double d = kInf;
  const auto& v = hole.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) d = std::min(d, distance_to_segment(p, v[j], v[i]));
  return d;
}

}  // namespace

HalfSwings longest_half_swings(const TransitionModel& model, double via_y) {
  // Left support: the swing (right) foot's via point is at (0, -via_y); after the landing at t,
  // the left foot rises to the via point (0, +via_y) of the right foot's frame.
  const double down_y = robot::lateral_sign(Side::right) * via_y, up_y = robot::lateral_sign(Side::left) * via_y;
  HalfSwings r;
  for (const wpg::Placement& t : model.left) {
    r.fall = std::max(r.fall, std::hypot(t.x, t.y - down_y));
    r.rise = std::max(r.rise, std::hypot(t.x - std::sin(t.yaw) * up_y, t.y + std::cos(t.yaw) * up_y));
  }
  return r;
}

double highest_swing(const TransitionModel& model) {
  double h = model.start_height;
  for (const SwingHeights& s : model.swings) h = std::max({h, s.down, s.up});
  return h;
}

DistanceField::DistanceField(const scene::Scene& scene, const robot::Robot& robot, const TransitionModel& model,
                             DistanceFieldOptions options)
    : h_(options.cell),
      swings_(longest_half_swings(model, robot.gait.via_y)),
      highest_(highest_swing(model)),
      via_y_(robot.gait.via_y),
      goal_radius_(scene.goal.radius) {
  ensure(h_ > 0 && swings_.fall > 0 && swings_.rise > 0, "DistanceField: a positive cell and a model with transitions");
  // The largest disk about the sole centre inside both the sole (scene.hpp) and the foot's
  // collision box (robot.foot_box, in the sole frame).
  sole_radius_ = std::min({robot.legs.foot_width / 2, robot.legs.foot_length / 2,
                           robot.foot_box.size.y() / 2 - std::fabs(robot.foot_box.centre.y()),
                           robot.foot_box.size.x() / 2 - std::fabs(robot.foot_box.centre.x())});
  sole_radius_ = std::max(0.0, sole_radius_);
  const double longest = std::max(swings_.fall, swings_.rise);
  hole_core_ = std::min(longest, (longest + via_y_) / 2);
  // The grid covers the floor and the via points beside it.
  const double pad = via_y_ + 2 * h_;
  x0_ = scene.bounds.xmin - pad;
  y0_ = scene.bounds.ymin - pad;
  nx_ = static_cast<std::size_t>(std::ceil((scene.bounds.xmax + pad - x0_) / h_));
  ny_ = static_cast<std::size_t>(std::ceil((scene.bounds.ymax + pad - y0_) / h_));
  blocked_.assign(nx_ * ny_, 0);
  in_hole_.assign(nx_ * ny_, 0);
  block_boxes(scene, robot, options.margin);
  block_holes(scene);
  compute_geodesics(scene.goal);
}

void DistanceField::block_boxes(const scene::Scene& scene, const robot::Robot& robot, double margin) {
  const double foot_top = robot.foot_box.centre.z() + robot.foot_box.size.z() / 2;
  const double half_diagonal = h_ * std::numbers::sqrt2 / 2;
  for (const scene::Box& box : scene.boxes) {
    // Standing on the floor (the foot box, at any sole height from 0 up, reaches its bottom) and
    // too tall for the highest swing to pass over it with the margin.
    if (!(box.bottom() < foot_top + margin && box.top() > highest_ - margin)) continue;
    double xmin = kInf, xmax = -kInf, ymin = kInf, ymax = -kInf;
    for (const Eigen::Vector2d& c : box.outline()) {
      xmin = std::min(xmin, c.x()), xmax = std::max(xmax, c.x());
      ymin = std::min(ymin, c.y()), ymax = std::max(ymax, c.y());
    }
    const auto i0 = static_cast<std::int64_t>(std::floor((xmin - sole_radius_ - x0_) / h_));
    const auto i1 = static_cast<std::int64_t>(std::floor((xmax + sole_radius_ - x0_) / h_));
    const auto j0 = static_cast<std::int64_t>(std::floor((ymin - sole_radius_ - y0_) / h_));
    const auto j1 = static_cast<std::int64_t>(std::floor((ymax + sole_radius_ - y0_) / h_));
    for (std::int64_t j = std::max<std::int64_t>(0, j0); j <= std::min<std::int64_t>(ny_ - 1, j1); ++j)
      for (std::int64_t i = std::max<std::int64_t>(0, i0); i <= std::min<std::int64_t>(nx_ - 1, i1); ++i) {
        const Eigen::Vector2d c(x0_ + (i + 0.5) * h_, y0_ + (j + 0.5) * h_);
        // Every point of the cell strictly within sole_radius of the outline (1-Lipschitz).
        if (distance_to_outline(box, c) + half_diagonal < sole_radius_) blocked_[j * nx_ + i] = 1;
      }
  }
}

void DistanceField::block_holes(const scene::Scene& scene) {
  const double half_diagonal = h_ * std::numbers::sqrt2 / 2;
  for (const scene::Hole& hole : scene.holes) {
    double xmin = kInf, xmax = -kInf, ymin = kInf, ymax = -kInf;
    for (const Eigen::Vector2d& c : hole.vertices) {
      xmin = std::min(xmin, c.x()), xmax = std::max(xmax, c.x());
      ymin = std::min(ymin, c.y()), ymax = std::max(ymax, c.y());
    }
    const auto i0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((xmin - x0_) / h_)));
    const auto i1 = std::min<std::int64_t>(nx_ - 1, static_cast<std::int64_t>(std::floor((xmax - x0_) / h_)));
    const auto j0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((ymin - y0_) / h_)));
    const auto j1 = std::min<std::int64_t>(ny_ - 1, static_cast<std::int64_t>(std::floor((ymax - y0_) / h_)));
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i) {
        const Eigen::Vector2d c(x0_ + (i + 0.5) * h_, y0_ + (j + 0.5) * h_);
        // Depth in the hole grown by the sole radius: at least sole_radius + the distance to the
        // hole's boundary (any way out crosses the boundary, then the grown band).
        if (!inside(hole, c)) continue;
        in_hole_[j * nx_ + i] = 1;
        if (sole_radius_ + distance_to_boundary(hole, c) - half_diagonal > hole_core_) blocked_[j * nx_ + i] = 1;
      }
  }
}

bool DistanceField::visible(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // Does the segment meet the interior of a blocked cell? Each cell's square is shrunk by eps,
  // so rounding can only let more segments through (shorter paths: the bound stays a bound).
  constexpr double eps = 1e-9;
  const double xmin = std::min(a.x(), b.x()), xmax = std::max(a.x(), b.x());
  const auto i0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((xmin - x0_) / h_)));
  const auto i1 = std::min<std::int64_t>(nx_ - 1, static_cast<std::int64_t>(std::floor((xmax - x0_) / h_)));
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  for (std::int64_t i = i0; i <= i1; ++i) {
    const double lo = std::max(xmin, x0_ + i * h_ + eps), hi = std::min(xmax, x0_ + (i + 1) * h_ - eps);
    if (lo > hi) continue;
    double ylo, yhi;
    if (dx == 0) {
      ylo = std::min(a.y(), b.y()), yhi = std::max(a.y(), b.y());
    } else {
      const double y_lo = a.y() + dy * (lo - a.x()) / dx, y_hi = a.y() + dy * (hi - a.x()) / dx;
      ylo = std::min(y_lo, y_hi), yhi = std::max(y_lo, y_hi);
    }
    const auto j0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((ylo - y0_) / h_)));
    const auto j1 = std::min<std::int64_t>(ny_ - 1, static_cast<std::int64_t>(std::floor((yhi - y0_) / h_)));
    for (std::int64_t j = j0; j <= j1; ++j) {
      if (!blocked_[static_cast<std::size_t>(j) * nx_ + static_cast<std::size_t>(i)]) continue;
      if (y0_ + j * h_ + eps < yhi && y0_ + (j + 1) * h_ - eps > ylo) return false;
    }
  }
  return true;
}

void DistanceField::compute_geodesics(const scene::Goal& goal) {
  // The goal disk is left free (its cells unblocked: fewer obstacles, a smaller bound), so that
  // a path to any point of it is at most `radius` shorter than a path to its centre.
  for (std::size_t j = 0; j < ny_; ++j)
    for (std::size_t i = 0; i < nx_; ++i) {
      const double cx = std::clamp(goal.x, x0_ + i * h_, x0_ + (i + 1) * h_);
      const double cy = std::clamp(goal.y, y0_ + j * h_, y0_ + (j + 1) * h_);
      if (std::hypot(cx - goal.x, cy - goal.y) <= goal.radius) blocked_[j * nx_ + i] = 0;
    }
  // The vertices where a shortest path among the blocked cells may bend: grid points at a convex
  // corner of the blocked cells (one of the four cells around blocked) or between two blocked
  // cells touching at a corner.
  auto blocked_at = [&](std::int64_t i, std::int64_t j) {
    return i >= 0 && j >= 0 && i < static_cast<std::int64_t>(nx_) && j < static_cast<std::int64_t>(ny_) &&
           blocked_[static_cast<std::size_t>(j) * nx_ + static_cast<std::size_t>(i)];
  };
  corners_.clear();
  for (std::int64_t j = 0; j <= static_cast<std::int64_t>(ny_); ++j)
    for (std::int64_t i = 0; i <= static_cast<std::int64_t>(nx_); ++i) {
      const bool a = blocked_at(i - 1, j - 1), b = blocked_at(i, j - 1), c = blocked_at(i - 1, j), d = blocked_at(i, j);
      const int n = a + b + c + d;
      if (n == 1 || (n == 2 && a == d)) corners_.push_back({x0_ + i * h_, y0_ + j * h_});
    }
  // Dijkstra over the visibility graph of the corners and the goal's centre: each corner's
  // shortest path to the centre.
  const Eigen::Vector2d g(goal.x, goal.y);
  const std::size_t n = corners_.size();
  corner_distance_.assign(n, kInf);
  std::vector<bool> done(n, false);
  for (std::size_t k = 0; k < n; ++k)
    if (visible(corners_[k], g)) corner_distance_[k] = (corners_[k] - g).norm();
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t best = n;
    for (std::size_t k = 0; k < n; ++k)
      if (!done[k] && corner_distance_[k] < kInf && (best == n || corner_distance_[k] < corner_distance_[best])) best = k;
    if (best == n) break;
    done[best] = true;
    for (std::size_t k = 0; k < n; ++k) {
      if (done[k]) continue;
      const double nd = corner_distance_[best] + (corners_[k] - corners_[best]).norm();
      if (nd < corner_distance_[k] && visible(corners_[best], corners_[k])) corner_distance_[k] = nd;
    }
  }
  // Each free cell's centre: the shortest of its visible ways (straight to the centre, or to a
  // corner and on), tried in increasing length until one is visible.
  distance_.assign(nx_ * ny_, kInf);
  std::vector<std::pair<double, std::size_t>> ways;
  for (std::size_t j = 0; j < ny_; ++j)
    for (std::size_t i = 0; i < nx_; ++i) {
      if (blocked_[j * nx_ + i]) continue;
      const Eigen::Vector2d c(x0_ + (i + 0.5) * h_, y0_ + (j + 0.5) * h_);
      ways.clear();
      ways.push_back({(c - g).norm(), n});
      for (std::size_t k = 0; k < n; ++k)
        if (corner_distance_[k] < kInf) ways.push_back({(c - corners_[k]).norm() + corner_distance_[k], k});
      std::make_heap(ways.begin(), ways.end(), std::greater<>());
      while (!ways.empty()) {
        std::pop_heap(ways.begin(), ways.end(), std::greater<>());
        const auto [length, k] = ways.back();
        ways.pop_back();
        if (visible(c, k == n ? g : corners_[k])) {
          distance_[j * nx_ + i] = length;
          break;
        }
      }
    }
}

std::int64_t DistanceField::index(double x, double y) const {
  const double fi = std::floor((x - x0_) / h_), fj = std::floor((y - y0_) / h_);
  if (!(fi >= 0 && fj >= 0 && fi < static_cast<double>(nx_) && fj < static_cast<double>(ny_))) return -1;
  return static_cast<std::int64_t>(fj) * static_cast<std::int64_t>(nx_) + static_cast<std::int64_t>(fi);
}

bool DistanceField::blocked(double x, double y) const {
  const std::int64_t k = index(x, y);
  return k >= 0 && blocked_[static_cast<std::size_t>(k)];
}

bool DistanceField::in_hole(double x, double y) const {
  const std::int64_t k = index(x, y);
  return k >= 0 && in_hole_[static_cast<std::size_t>(k)];
}

std::size_t DistanceField::blocked_cells() const {
  return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), std::uint8_t{1}));
}

double DistanceField::cell_distance(double x, double y) const {
  const std::int64_t k = index(x, y);
  return k < 0 ? kInf : distance_[static_cast<std::size_t>(k)];
}

double DistanceField::path_lower_bound(double x, double y) const {
  const std::int64_t k = index(x, y);
  if (k < 0 || blocked_[static_cast<std::size_t>(k)]) return 0;
  const double d = distance_[static_cast<std::size_t>(k)];
  if (d == kInf) return kInf;
  // From (x, y) straight to its cell's centre (inside a free cell), then the centre's shortest
  // path: d <= |(x, y) - centre| + L + radius.
  return std::max(0.0, d - h_ * std::numbers::sqrt2 / 2 - goal_radius_);
}

double DistanceField::steps_lower_bound(const scene::Footprint& support) const {
  const double yaw = support.theta_deg * std::numbers::pi / 180;
  const double vy = robot::lateral_sign(robot::other(support.foot)) * via_y_;
  const double via_x = support.x - std::sin(yaw) * vy, via_y = support.y + std::cos(yaw) * vy;
  const double pair = swings_.rise + swings_.fall;
  // Whole half-swing pairs; the 1e-9 keeps rounding from lifting an exact multiple to the next one.
  auto pairs = [&](double length) { return length == kInf ? kInf : std::max(0.0, std::ceil(length / pair - 1e-9)); };
  // The support foot ends a plan of n steps only if n is even: rise, fall, ..., rise, fall.
  const double by_support = 2 * pairs(path_lower_bound(support.x, support.y));
  // The swing foot only if n is odd: fall, then (n - 1) / 2 pairs.
  const double by_swing = 1 + 2 * pairs(std::max(0.0, path_lower_bound(via_x, via_y) - swings_.fall));
  return std::min(by_support, by_swing);
}

}  // namespace footlab::planners::discrete
