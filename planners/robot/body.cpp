#include "planners/robot/body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fcl/narrowphase/distance.h>

#include "planners/robot/link_geometry.hpp"

namespace footlab::planners::robot {

const char* link_name(int link) {
  static const char* names[kLinks] = {"waist",      "right_thigh", "right_shin", "right_foot",
                                      "left_thigh", "left_shin",   "left_foot"};
  return names[link];
}

BodyFrames body_frames(const Robot& robot, const Pose& waist, const JointVector& q) {
  BodyFrames f;
  f.link[Link::waist] = waist;
  for (Side side : {Side::right, Side::left}) set_leg_frames(f, side, leg_frames(robot, side, waist, leg_angles(q, side)));
  return f;
}

void set_leg_frames(BodyFrames& f, Side side, const LegFrames& leg) {
  const int thigh = side == Side::right ? right_thigh : left_thigh;
  f.link[thigh] = leg.thigh;
  f.link[thigh + 1] = leg.shin;
  f.link[thigh + 2] = leg.foot;
}

MassPoints mass_points(const Robot& robot, const BodyFrames& frames) {
  MassPoints m;
  for (int i = 0; i < kLinks; ++i) {
    const PointMass& pm = i == Link::waist                           ? robot.waist_mass
                          : (i == right_thigh || i == left_thigh) ? robot.thigh_mass
                          : (i == right_shin || i == left_shin)   ? robot.shin_mass
                                                                  : robot.foot_mass;
    m.position[i] = frames.link[i].apply(pm.com);
    m.mass[i] = pm.mass;
  }
  return m;
}

double joint_limit_distance(const Robot& robot, const JointVector& q) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kJoints; ++i)
    d = std::min({d, q[i] - robot.limits.lower[i], robot.limits.upper[i] - q[i]});
  return d;
}

struct SelfCollision::Shapes {
  std::array<std::shared_ptr<fcl::CollisionGeometryd>, kLinks> geometry;
  std::array<Pose, kLinks> offset;          // shape frame in the link frame
  std::array<double, kLinks> sphere_radius;  // bounding sphere about the shape's centre
  // The shape as a Minkowski sum: the box (or segment) of half extents `half_extent` along the
  // shape frame's axes, plus a ball of `radius` (0 for a box; a capsule's segment lies on z).
  std::array<Eigen::Vector3d, kLinks> half_extent;
  std::array<double, kLinks> radius;
};

namespace {
// max over x in the shape of n . (x - centre), for a unit world axis n and shape rotation R.
double support_extent(const Eigen::Matrix3d& R, const Eigen::Vector3d& half_extent, double radius,
                      const Eigen::Vector3d& n) {
  return (R.transpose() * n).cwiseAbs().dot(half_extent) + radius;
}
}  // namespace

SelfCollision::SelfCollision(const Robot& robot) : robot_(&robot), shapes_(std::make_unique<Shapes>()) {
  auto box_shape = [&](int link, const Box& b) {
    shapes_->geometry[link] = link_geometry(robot, link);
    shapes_->offset[link] = link_geometry_offset(robot, link);
    shapes_->sphere_radius[link] = link_bounding_radius(robot, link);
    shapes_->half_extent[link] = b.size / 2;
    shapes_->radius[link] = 0;
  };
  auto capsule_shape = [&](int link, const Capsule& c) {
    shapes_->geometry[link] = link_geometry(robot, link);
    shapes_->offset[link] = link_geometry_offset(robot, link);
    shapes_->sphere_radius[link] = link_bounding_radius(robot, link);
    shapes_->half_extent[link] = {0, 0, (c.to - c.from) / 2};
    shapes_->radius[link] = c.radius;
  };
  box_shape(Link::waist, robot.waist_box);
  capsule_shape(right_thigh, robot.thigh_capsule);
  capsule_shape(left_thigh, robot.thigh_capsule);
  capsule_shape(right_shin, robot.shin_capsule);
  capsule_shape(left_shin, robot.shin_capsule);
  box_shape(right_foot, robot.foot_box);
  box_shape(left_foot, robot.foot_box);
  auto adjacent = [](int a, int b) {
    return (a == Link::waist && (b == right_thigh || b == left_thigh)) ||
           (b == a + 1 && a != Link::waist && a != right_foot);
  };
  for (int a = 0; a < kLinks; ++a)
    for (int b = a + 1; b < kLinks; ++b)
      if (!adjacent(a, b)) pairs_.emplace_back(a, b);
}

SelfCollision::~SelfCollision() = default;

double SelfCollision::pair_distance(const BodyFrames& frames, int a, int b) const {
  auto transform = [&](int link) {
    const Pose p = frames.link[link] * shapes_->offset[link];
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = p.R;
    tf.translation() = p.p;
    return tf;
  };
  const fcl::Transform3d ta = transform(a), tb = transform(b);
  fcl::DistanceRequestd request;
  request.enable_nearest_points = false;
  fcl::DistanceResultd result;
  const double d = fcl::distance(shapes_->geometry[a].get(), ta, shapes_->geometry[b].get(), tb, request, result);
  if (d > 0) return d;
  // Intersecting: ask for the penetration depth (negative). FCL's EPA can fail on degenerate
  // contacts (coplanar box faces); the pair then counts as touching (distance 0).
  try {
    fcl::DistanceRequestd signed_request;
    signed_request.enable_signed_distance = true;
    fcl::DistanceResultd signed_result;
    const double s = fcl::distance(shapes_->geometry[a].get(), ta, shapes_->geometry[b].get(), tb,
                                   signed_request, signed_result);
    return std::min(s, 0.0);
  } catch (const std::exception&) {
    return 0.0;
  }
}

double SelfCollision::distance_lower_bound(const BodyFrames& frames, int a, int b) const {
  const Shapes& S = *shapes_;
  const Eigen::Vector3d ca = frames.link[a].apply(S.offset[a].p), cb = frames.link[b].apply(S.offset[b].p);
  const Eigen::Vector3d d = cb - ca;
  const double centre_distance = d.norm();
  // Bounding spheres: |ca - cb| - r_a - r_b.
  double lower = centre_distance - S.sphere_radius[a] - S.sphere_radius[b];
  // Separating axes: for any unit n and x in A, y in B, |y - x| >= n.(y - x) >= |n.d| - h_A(n)
  // - h_B(n) with h the support extents about the centres. Axes: the centre line and the
  // shapes' own axes (the face normals of boxes).
  const Eigen::Matrix3d &Ra = frames.link[a].R, &Rb = frames.link[b].R;  // shape axes = link axes
  auto gap = [&](const Eigen::Vector3d& n) {
    return std::abs(n.dot(d)) - support_extent(Ra, S.half_extent[a], S.radius[a], n) -
           support_extent(Rb, S.half_extent[b], S.radius[b], n);
  };
  if (centre_distance > 0) lower = std::max(lower, gap(d / centre_distance));
  for (int i = 0; i < 3; ++i) lower = std::max({lower, gap(Ra.col(i)), gap(Rb.col(i))});
  return lower;
}

double SelfCollision::min_distance(const BodyFrames& frames, double bound) const {
  // A pair can lower the minimum only if its distance is below the current one; its lower
  // bound (less a slack that covers rounding and FCL's tolerance) tells when it cannot.
  double best = bound;
  for (const auto& [a, b] : pairs_) {
    if (distance_lower_bound(frames, a, b) - kSlack >= best) continue;
    best = std::min(best, pair_distance(frames, a, b));
  }
  return best;
}

LinkTravel::LinkTravel(const Robot& robot) {
  for (int k = 0; k < kLinks; ++k) offset_[k] = link_geometry_offset(robot, k).p, radius_[k] = link_bounding_radius(robot, k);
}

const std::array<double, kLinks>& LinkTravel::next(const BodyFrames& frames) {
  for (int k = 0; k < kLinks; ++k) {
    const Eigen::Vector3d c = frames.link[k].apply(offset_[k]);
    const Eigen::Matrix3d& R = frames.link[k].R;  // the shape's axes are the link's
    moved_[k] = started_ ? (c - centre_[k]).norm() + (R - rotation_[k]).norm() * radius_[k]
                         : std::numeric_limits<double>::infinity();
    centre_[k] = c, rotation_[k] = R;
  }
  started_ = true;
  return moved_;
}

SelfCollision::Sweep::Sweep(const SelfCollision& collision)
    : collision_(&collision), travel_(*collision.robot_),
      lower_(collision.pairs().size(), -std::numeric_limits<double>::infinity()) {}

double SelfCollision::Sweep::min_distance(const BodyFrames& frames, double bound) {
  const std::array<double, kLinks>& moved = travel_.next(frames);
  double best = bound;
  const auto& pairs = collision_->pairs_;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto [a, b] = pairs[i];
    double& lower = lower_[i];
    lower -= moved[a] + moved[b];  // -infinity for the first configuration
    if (lower - kSlack >= best) continue;
    lower = std::max(lower, collision_->distance_lower_bound(frames, a, b));
    if (lower - kSlack >= best) continue;
    const double d = collision_->pair_distance(frames, a, b);
    best = std::min(best, d);
    // FCL's distance is within its tolerance (< kSlack) of the true one: d - kSlack is a lower
    // bound. Not for intersecting pairs, whose value may be EPA's fallback 0.
    if (d > 0) lower = std::max(lower, d - kSlack);
  }
  return best;
}

}  // namespace footlab::planners::robot
