#pragma once
// An audit of an executed run, independent of the planner's checks (no FCL, no swept volume, no
// obstacle point): every executed sample's links (the capsules and boxes of the robot file, at
// the joint angles played) against the boxes as they were at that sample's time. Capsules by
// the distance from their segment to the box (convex along the segment: golden-section search),
// boxes by the separating-axis theorem (15 axes).
#include <string>
#include <vector>

#include "planners/replanning/loop.hpp"

namespace footlab::planners::replanning {

struct AuditHit {
  double t = 0;
  int link = 0;
  std::size_t box = 0;  // index among the boxes present then
};

// The samples of `run` whose bodies meet a box (at most `limit` reported).
std::vector<AuditHit> audit_collisions(const robot::Robot& robot, const Scenario& scenario, const Run& run,
                                       std::size_t limit = 100);

// Geometric primitives, exposed for the tests: an oriented box (centre, axes as columns,
// half-sizes).
struct Obb {
  Eigen::Vector3d centre, half;
  Eigen::Matrix3d axes;
};
Obb obb_of(const scene::Box& box);
double point_box_distance(const Eigen::Vector3d& p, const Obb& box);
double segment_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Obb& box);
bool boxes_overlap(const Obb& a, const Obb& b);  // closed boxes: touching counts

}  // namespace footlab::planners::replanning
