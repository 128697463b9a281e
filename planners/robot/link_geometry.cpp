#include "planners/robot/link_geometry.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>

namespace footlab::planners::robot {

namespace {
bool is_box(int link) { return link == waist || link == right_foot || link == left_foot; }
const Box& box_of(const Robot& robot, int link) { return link == waist ? robot.waist_box : robot.foot_box; }
const Capsule& capsule_of(const Robot& robot, int link) {
  return link == right_thigh || link == left_thigh ? robot.thigh_capsule : robot.shin_capsule;
}
}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> link_geometry(const Robot& robot, int link) {
  if (is_box(link)) {
    const Box& b = box_of(robot, link);
    return std::make_shared<fcl::Boxd>(b.size.x(), b.size.y(), b.size.z());
  }
  const Capsule& c = capsule_of(robot, link);
  return std::make_shared<fcl::Capsuled>(c.radius, c.to - c.from);
}

Pose link_geometry_offset(const Robot& robot, int link) {
  if (is_box(link)) return {Eigen::Matrix3d::Identity(), box_of(robot, link).centre};
  const Capsule& c = capsule_of(robot, link);
  return {Eigen::Matrix3d::Identity(), {0, 0, -(c.from + c.to) / 2}};
}

double link_bounding_radius(const Robot& robot, int link) {
  if (is_box(link)) return box_of(robot, link).size.norm() / 2;
  const Capsule& c = capsule_of(robot, link);
  return (c.to - c.from) / 2 + c.radius;
}

}  // namespace footlab::planners::robot
