#pragma once
// The FCL collision shape of each link of the lower body (the boxes and capsules of the robot
// file) and where it sits in the link's frame: one definition for self-collision (body.cpp) and
// for collision with the environment (planners/scene).
#include <memory>

#include <fcl/geometry/collision_geometry.h>

#include "planners/robot/body.hpp"

namespace footlab::planners::robot {

std::shared_ptr<fcl::CollisionGeometryd> link_geometry(const Robot& robot, int link);
// The shape's frame in the link's frame: a box at its centre, a capsule at its segment's middle.
Pose link_geometry_offset(const Robot& robot, int link);
// The radius of a ball about the shape's centre (the origin of its frame) that contains it.
double link_bounding_radius(const Robot& robot, int link);

}  // namespace footlab::planners::robot
