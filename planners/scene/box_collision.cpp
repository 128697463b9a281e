#include "planners/scene/box_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "planners/robot/link_geometry.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::scene {

fcl::Transform3d to_fcl(const robot::Pose& pose) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = pose.R;
  tf.translation() = pose.p;
  return tf;
}

BoxObstacles::BoxObstacles(const Scene& scene) {
  for (const Box& b : scene.boxes) {
    shapes_.push_back(std::make_shared<fcl::Boxd>(b.size.x(), b.size.y(), b.size.z()));
    poses_.push_back(to_fcl(robot::yaw_pose(b.centre.x(), b.centre.y(), b.centre.z(), b.yaw_deg * std::numbers::pi / 180)));
    centres_.push_back(b.centre);
    radii_.push_back(b.size.norm() / 2);
    rotations_.push_back(poses_.back().linear());
    half_sizes_.push_back(b.size / 2);
  }
}

namespace {
bool spheres_apart(const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& pose, const Eigen::Vector3d& centre,
                   double radius) {
  const Eigen::Vector3d c = pose * geometry.aabb_center;
  return (c - centre).norm() > geometry.aabb_radius + radius;
}
}  // namespace

bool BoxObstacles::collides(std::size_t i, const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& pose) const {
  if (spheres_apart(geometry, pose, centres_[i], radii_[i])) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&geometry, pose, shapes_[i].get(), poses_[i], request, result) > 0;
}

bool BoxObstacles::collides(const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& pose) const {
  for (std::size_t i = 0; i < shapes_.size(); ++i)
    if (collides(i, geometry, pose)) return true;
  return false;
}

double BoxObstacles::lower_bound(std::size_t i, const Eigen::Vector3d& c, double r) const {
  // c in the box's frame, and its distance to the box [-h, h] (0 inside).
  const Eigen::Vector3d local = rotations_[i].transpose() * (c - centres_[i]);
  return (local.cwiseAbs() - half_sizes_[i]).cwiseMax(0.0).norm() - r;
}

double BoxObstacles::distance(const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& pose) const {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    d = std::min(d, std::max(0.0, fcl::distance(&geometry, pose, shapes_[i].get(), poses_[i], request, result)));
  }
  return d;
}

RobotBoxCollision::RobotBoxCollision(const robot::Robot& robot, const Scene& scene) : boxes_(scene) {
  for (int link = 0; link < robot::kLinks; ++link) {
    geometry_[link] = robot::link_geometry(robot, link);
    geometry_[link]->computeLocalAABB();
    offset_[link] = robot::link_geometry_offset(robot, link);
  }
}

bool RobotBoxCollision::collides(const robot::BodyFrames& frames, const std::vector<int>& links) const {
  if (boxes_.size() == 0) return false;
  auto test = [&](int link) { return boxes_.collides(*geometry_[link], to_fcl(frames.link[link] * offset_[link])); };
  if (links.empty()) {
    for (int link = 0; link < robot::kLinks; ++link)
      if (test(link)) return true;
    return false;
  }
  for (int link : links)
    if (test(link)) return true;
  return false;
}

namespace {
// Rounding in the carried bounds and FCL's tolerance: a pair whose bound exceeds this is apart.
constexpr double kSlack = 1e-5;  // m
}  // namespace

RobotBoxCollision::Sweep::Sweep(const robot::Robot& robot, const RobotBoxCollision& collision)
    : collision_(&collision), travel_(robot),
      lower_(robot::kLinks * collision.boxes_.size(), -std::numeric_limits<double>::infinity()) {}

bool RobotBoxCollision::Sweep::collides(const robot::BodyFrames& frames) {
  const BoxObstacles& boxes = collision_->boxes_;
  const std::size_t n = boxes.size();
  if (n == 0) return false;
  const std::array<double, robot::kLinks>& moved = travel_.next(frames);
  if (stale_) std::fill(lower_.begin(), lower_.end(), -std::numeric_limits<double>::infinity()), stale_ = false;
  for (int link = 0; link < robot::kLinks; ++link) {
    double* lower = lower_.data() + static_cast<std::size_t>(link) * n;
    bool placed = false;
    fcl::Transform3d pose;
    for (std::size_t i = 0; i < n; ++i) {
      lower[i] -= moved[link];  // -infinity for the first configuration
      if (lower[i] > kSlack) continue;
      lower[i] = boxes.lower_bound(i, travel_.centre(link), travel_.radius(link));
      if (lower[i] > kSlack) continue;
      if (!placed) pose = to_fcl(frames.link[link] * collision_->offset_[link]), placed = true;
      if (boxes.collides(i, *collision_->geometry_[link], pose)) {
        stale_ = true;  // the bounds of the pairs not reached were not carried
        return true;
      }
    }
  }
  return false;
}

robot::BodyFrames to_world(const Footprint& start, const robot::BodyFrames& frames) {
  const robot::Pose world = robot::yaw_pose(start.x, start.y, 0, start.theta_deg * std::numbers::pi / 180);
  robot::BodyFrames out = frames;
  for (auto& f : out.link) f = world * f;
  return out;
}

robot::BodyFrames standing_frames(const robot::Robot& robot, const Footprint& support) {
  // Any ground placement: at t = 0 a downward half-step is in the via-point posture.
  const double lateral = -robot::lateral_sign(support.foot) * robot.gait.via_y;
  const wpg::Sequence seq({wpg::HalfStep(robot, wpg::HalfStepKind::downward, support.foot, {0, 0, 0}, {0, lateral, 0})});
  const std::vector<wpg::Sample> s = wpg::sample(robot, seq, robot.gait.sample_dt, 0, 0);
  const wpg::Sample& first = s.front();
  return to_world(support, robot::body_frames(robot, wpg::waist_pose(robot, first.state), first.q));
}

}  // namespace footlab::planners::scene
