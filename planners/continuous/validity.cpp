#include "planners/continuous/validity.hpp"

#include <cmath>
#include <numbers>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

namespace footlab::planners::continuous {

double halton(std::size_t i, unsigned base) {
  double f = 1, r = 0;
  while (i > 0) {
    f /= base;
    r += f * static_cast<double>(i % base);
    i /= base;
  }
  return r;
}

struct Validity::Fcl {
  std::shared_ptr<fcl::Boxd> upper;
  std::vector<std::shared_ptr<fcl::Boxd>> boxes;  // the boxes taller than h_m, grown by the margin
  std::vector<fcl::Transform3d> poses;
};

namespace {
int index(Part p) { return p == Part::left ? 0 : 1; }
double angle_difference(double a, double b) { return std::remainder(a - b, 2 * std::numbers::pi); }
}  // namespace

Validity::Validity(const ContinuousModel& model, const Obstacles& obstacles, const ValidityOptions& options)
    : model_(model), obstacles_(obstacles), options_(options), fcl_(std::make_unique<Fcl>()) {
  // Candidates of Φ_L at the origin: Halton points (bases 2, 3) of the part's bounding rectangle
  // that fall in the part, after the part's deepest point; yaw offsets from base 5.
  const double r2 = model.phi.r / 2, h2 = model.phi.h / 2;
  unit_left_.push_back({0, (r2 + h2) / 2});
  yaw_offsets_.push_back(0);
  for (std::size_t i = 1; static_cast<int>(unit_left_.size()) < options.samples; ++i) {
    const Vec2 p{-r2 + 2 * r2 * halton(i, 2), h2 + (r2 - h2) * halton(i, 3)};
    if (norm(p) > r2) continue;
    unit_left_.push_back(p);
    yaw_offsets_.push_back(model.phi.yaw_tolerance * (2 * halton(i, 5) - 1));
  }
  for (double a : yaw_offsets_) offset_dirs_.push_back({std::cos(a), std::sin(a)});
  // Rows of Φ_L at the origin: chords at the middles of `rows` equal bands between the chord
  // y = h/2 and the arc's top y = r/2 (strictly inside the part).
  for (int k = 0; k < options.rows; ++k) {
    const double y = h2 + (r2 - h2) * (k + 0.5) / options.rows;
    row_y_.push_back(y);
    row_half_.push_back(std::sqrt(r2 * r2 - y * y));
  }
  const double t = model.phi.yaw_tolerance * (1 - 1e-9);
  row_yaw_offsets_ = {0, t / 2, -t / 2, t, -t};
  for (double a : row_yaw_offsets_) row_offset_dirs_.push_back({std::cos(a), std::sin(a)});
  const double m = options.margin;
  lower_reach_ = std::hypot(model.lower.length / 2 + m, model.lower.width / 2 + m);
  fcl_->upper = std::make_shared<fcl::Boxd>(model.upper.length + 2 * m, model.upper.width + 2 * m,
                                            model.upper.top - model.h_m + 2 * m);
  for (std::size_t i = 0; i < obstacles.boxes.size(); ++i) {
    const ObstacleBox& b = obstacles.boxes[i];
    if (b.bottom() < model.h_m) {
      low_rects_.emplace_back(footprint(b));
      low_reach_.push_back(low_rects_.back().reach());
      low_polygons_.push_back(convex_polygon(low_rects_.back()));
    }
    if (b.top() <= model.h_m) continue;
    fcl_->boxes.push_back(std::make_shared<fcl::Boxd>(b.size.x(), b.size.y(), b.size.z()));
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tf.translation() = b.centre;
    fcl_->poses.push_back(tf);
  }
  for (const auto& hole : obstacles.holes) low_polygons_.push_back(convex_hull(hole));
}

Validity::~Validity() = default;

ValidityStats Validity::stats() const { return {checks_.load(), cache_hits_.load(), sampled_.load()}; }

void Validity::clear_cache() {
  std::lock_guard<std::mutex> lock(mutex_);
  cache_[0].clear(), cache_[1].clear();
}

bool Validity::upper_box_free(const PhiConfig& c) const {
  const Vec2 dir{std::cos(c.theta), std::sin(c.theta)};
  const Vec2 centre = c.c + model_.upper.centre_x * dir;
  // Over the floor, as the lower boxes are (the floor's bounds are the room's walls): its
  // footprint grown by the margin, corner by corner.
  const OrientedRect upper_rect(centre, dir, model_.upper.length / 2 + options_.margin, model_.upper.width / 2 + options_.margin);
  if (!rect_inside_bounds(upper_rect, obstacles_)) return false;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(c.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = Eigen::Vector3d(centre.x, centre.y, (model_.h_m + model_.upper.top) / 2);
  const double reach = std::hypot(model_.upper.length, model_.upper.width) / 2 + options_.margin;
  fcl::CollisionRequestd request;
  for (std::size_t i = 0; i < fcl_->boxes.size(); ++i) {
    const Eigen::Vector3d& p = fcl_->poses[i].translation();
    const double other = fcl_->boxes[i]->side.head<2>().norm() / 2;
    const double dx = p.x() - centre.x, dy = p.y() - centre.y, apart = reach + other;
    if (dx * dx + dy * dy > apart * apart) continue;
    fcl::CollisionResultd result;
    if (fcl::collide(fcl_->upper.get(), tf, fcl_->boxes[i].get(), fcl_->poses[i], request, result) > 0) return false;
  }
  return true;
}

Rect Validity::lower_rect(const FootPose& f) const {
  return {f.p + rotate({model_.lower.centre_x, 0}, f.theta), f.theta, model_.lower.length / 2 + options_.margin,
          model_.lower.width / 2 + options_.margin};
}

bool Validity::lower_box_free(const FootPose& f) const { return lower_box_free(f.p, {std::cos(f.theta), std::sin(f.theta)}); }

bool Validity::lower_box_free(Vec2 p, Vec2 dir) const {
  // lower_rect without its trigonometry.
  const OrientedRect r(p + model_.lower.centre_x * dir, dir, model_.lower.length / 2 + options_.margin,
                       model_.lower.width / 2 + options_.margin);
  if (!rect_inside_bounds(r, obstacles_)) return false;
  for (std::size_t i = 0; i < low_rects_.size(); ++i) {
    const Vec2 d = low_rects_[i].centre - r.centre;
    const double apart = lower_reach_ + low_reach_[i];
    if (dot(d, d) > apart * apart) continue;  // too far apart to meet
    if (rects_overlap(r, low_rects_[i])) return false;
  }
  for (const auto& hole : obstacles_.holes)
    if (rect_meets_polygon(r, hole)) return false;
  return true;
}

bool Validity::pose_in_part(const PhiConfig& c, Part part, const FootPose& f) const {
  return part_depth(model_.phi, c, part, f.p) >= 0 &&
         std::abs(angle_difference(f.theta, c.theta)) <= model_.phi.yaw_tolerance;
}

FootPose Validity::candidate(const PhiConfig& c, Vec2 phi_dir, Part part, std::size_t i, Vec2& dir) const {
  const double scale = part == Part::left ? 1 - c.delta : 1 + c.delta, side = part == Part::left ? 1 : -1;
  const Vec2 u = scale * Vec2{unit_left_[i].x, side * unit_left_[i].y};
  const Vec2 o{offset_dirs_[i].x, side * offset_dirs_[i].y};  // the offset's direction, mirrored for Φ_R
  dir = rotate(o, phi_dir);
  return {c.c + rotate(u, phi_dir), c.theta + side * yaw_offsets_[i]};
}

std::vector<FootPose> Validity::candidates(const PhiConfig& c, Part part) const {
  const Vec2 phi_dir{std::cos(c.theta), std::sin(c.theta)};
  std::vector<FootPose> out;
  out.reserve(unit_left_.size());
  Vec2 dir;
  for (std::size_t i = 0; i < unit_left_.size(); ++i) out.push_back(candidate(c, phi_dir, part, i, dir));
  return out;
}

std::optional<FootPose> Validity::free_pose_on_rows(const PhiConfig& c, Vec2 phi_dir, Part part) const {
  const double scale = part == Part::left ? 1 - c.delta : 1 + c.delta, side = part == Part::left ? 1 : -1;
  const Vec2 across = perp_left(phi_dir);
  thread_local std::vector<Interval> blocked;
  for (std::size_t j = 0; j < row_yaw_offsets_.size(); ++j) {
    const Vec2 o{row_offset_dirs_[j].x, side * row_offset_dirs_[j].y};
    const Vec2 d = rotate(o, phi_dir);
    for (std::size_t k = 0; k < row_y_.size(); ++k) {
      const Vec2 foot0 = c.c + (scale * side * row_y_[k]) * across;  // the foot at s = 0
      const SlidingRect r{foot0 + model_.lower.centre_x * d, scale * phi_dir, d, perp_left(d),
                          model_.lower.length / 2 + options_.margin, model_.lower.width / 2 + options_.margin};
      const Interval range = [&] {
        const Interval b = inside_bounds_interval(r, obstacles_);
        return Interval{std::max(b.lo, -row_half_[k]), std::min(b.hi, row_half_[k])};
      }();
      if (range.empty()) continue;
      blocked.clear();
      const double near = lower_reach_ + scale * row_half_[k];
      for (const ConvexPolygon& p : low_polygons_) {
        const Vec2 apart = p.centre - r.c0;
        if (dot(apart, apart) > (near + p.reach) * (near + p.reach)) continue;
        if (const Interval b = meeting_interval(r, p); !b.empty()) blocked.push_back(b);
      }
      const std::optional<double> s = longest_free_midpoint(range, blocked);
      if (!s) continue;
      const Vec2 foot = foot0 + (*s * scale) * phi_dir;
      ++sampled_;
      if (lower_box_free(foot, d)) return FootPose{foot, c.theta + side * row_yaw_offsets_[j]};
    }
  }
  return std::nullopt;
}

std::optional<FootPose> Validity::free_pose(const PhiConfig& c, Part part) const {
  if (options_.cache_size > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const FootPose& f : cache_[index(part)])
      if (pose_in_part(c, part, f)) {
        ++cache_hits_;
        return f;
      }
  }
  const Vec2 phi_dir{std::cos(c.theta), std::sin(c.theta)};
  // The part's deepest point at Φ's yaw, then the rows.
  Vec2 dir;
  std::optional<FootPose> found = candidate(c, phi_dir, part, 0, dir);
  ++sampled_;
  if (!lower_box_free(found->p, dir)) found = free_pose_on_rows(c, phi_dir, part);
  if (found && options_.cache_size > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& cache = cache_[index(part)];
    cache.push_front(*found);
    if (static_cast<int>(cache.size()) > options_.cache_size) cache.pop_back();
  }
  return found;
}

Verdict Validity::check(const PhiConfig& c) const {
  ++checks_;
  Verdict v;
  if (std::abs(c.delta) > model_.phi.delta_max) return v;
  v.upper_free = upper_box_free(c);
  if (!v.upper_free) return v;
  v.left = free_pose(c, Part::left);
  if (!v.left) return v;
  v.right = free_pose(c, Part::right);
  v.valid = v.right.has_value();
  return v;
}

}  // namespace footlab::planners::continuous
