#include "planners/replanning/collision_audit.hpp"

#include <cmath>
#include <numbers>

#include "planners/robot/body.hpp"
#include "planners/scene/box_collision.hpp"

namespace footlab::planners::replanning {

Obb obb_of(const scene::Box& box) {
  const double a = box.yaw_deg * std::numbers::pi / 180;
  Obb o;
  o.centre = box.centre;
  o.half = box.size / 2;
  o.axes << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return o;
}

double point_box_distance(const Eigen::Vector3d& p, const Obb& box) {
  const Eigen::Vector3d local = box.axes.transpose() * (p - box.centre);
  const Eigen::Vector3d outside = (local.cwiseAbs() - box.half).cwiseMax(0.0);
  return outside.norm();
}

double segment_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Obb& box) {
  // The distance to a convex set is convex along a segment: golden-section search on [0, 1].
  auto f = [&](double u) { return point_box_distance(a + u * (b - a), box); };
  const double g = (std::sqrt(5.0) - 1) / 2;
  double lo = 0, hi = 1, x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < 60; ++i) {
    if (f1 <= f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
    else lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
  }
  return std::min({f(0), f(1), f((lo + hi) / 2)});
}

bool boxes_overlap(const Obb& a, const Obb& b) {
  auto separated_along = [&](const Eigen::Vector3d& axis) {
    if (axis.squaredNorm() < 1e-20) return false;  // parallel edges: covered by the face axes
    const double ra = (a.axes.transpose() * axis).cwiseAbs().dot(a.half);
    const double rb = (b.axes.transpose() * axis).cwiseAbs().dot(b.half);
    return std::abs(axis.dot(b.centre - a.centre)) > ra + rb;
  };
  for (int i = 0; i < 3; ++i)
    if (separated_along(a.axes.col(i)) || separated_along(b.axes.col(i))) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (separated_along(a.axes.col(i).cross(b.axes.col(j)))) return false;
  return true;
}

std::vector<AuditHit> audit_collisions(const robot::Robot& robot, const Scenario& scenario, const Run& run,
                                       std::size_t limit) {
  std::vector<AuditHit> hits;
  std::vector<Obb> boxes;
  std::size_t epoch = static_cast<std::size_t>(-1);
  for (std::size_t i = 0; i < run.executed.size() && hits.size() < limit; ++i) {
    if (run.events_applied[i] != epoch) {
      epoch = run.events_applied[i];
      boxes.clear();
      for (const scene::Box& b : scene_of(scenario, world_after(scenario, epoch)).boxes) boxes.push_back(obb_of(b));
    }
    if (boxes.empty()) continue;
    const wpg::Sample& s = run.executed[i];
    const robot::BodyFrames frames =
        scene::to_world(scenario.scene.start, robot::body_frames(robot, wpg::waist_pose(robot, s.state), s.q));
    for (int link = 0; link < robot::kLinks; ++link) {
      const robot::Pose& f = frames.link[link];
      const bool is_box = link == robot::waist || link == robot::left_foot || link == robot::right_foot;
      Obb body;
      Eigen::Vector3d a, b;
      double radius = 0;
      if (is_box) {
        const robot::Box& shape = link == robot::waist ? robot.waist_box : robot.foot_box;
        body = {f.apply(shape.centre), shape.size / 2, f.R};
      } else {
        const robot::Capsule& c = link == robot::left_thigh || link == robot::right_thigh ? robot.thigh_capsule
                                                                                           : robot.shin_capsule;
        a = f.apply({0, 0, -c.from}), b = f.apply({0, 0, -c.to}), radius = c.radius;
      }
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        const bool hit = is_box ? boxes_overlap(body, boxes[k]) : segment_box_distance(a, b, boxes[k]) <= radius;
        if (hit) {
          hits.push_back({s.t, link, k});
          break;
        }
      }
    }
  }
  return hits;
}

}  // namespace footlab::planners::replanning
