#pragma once
// The boxes of a scene as FCL objects, and the robot's bodies (the FCL shapes of the robot file)
// against them. Used to validate the start, by the discrete planners' upper-body test and by the
// smoothing of a plan, which checks the real bodies (§5.3.2).
#include <memory>
#include <vector>

#include <fcl/geometry/collision_geometry.h>
#include <fcl/geometry/shape/box.h>

#include "planners/robot/body.hpp"
#include "planners/scene/scene.hpp"

namespace footlab::planners::scene {

fcl::Transform3d to_fcl(const robot::Pose& pose);

class BoxObstacles {
 public:
  explicit BoxObstacles(const Scene& scene);
  std::size_t size() const { return shapes_.size(); }
  const fcl::Boxd& shape(std::size_t i) const { return *shapes_[i]; }
  const fcl::Transform3d& pose(std::size_t i) const { return poses_[i]; }

  // Does `geometry` placed at `pose` meet a box (touching counts)? FCL narrowphase after a
  // bounding-sphere test; `geometry` must have its local AABB computed (computeLocalAABB()).
  bool collides(const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& pose) const;
  // The same against box i alone.
  bool collides(std::size_t i, const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& pose) const;
  // A lower bound of the distance from box i to a shape inside the ball of centre c and radius r:
  // the distance from c to the box, less r (negative when they may meet).
  double lower_bound(std::size_t i, const Eigen::Vector3d& c, double r) const;
  // The smallest distance from `geometry` at `pose` to a box (0 when they meet; +inf: no box).
  double distance(const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& pose) const;

 private:
  std::vector<std::shared_ptr<fcl::Boxd>> shapes_;
  std::vector<fcl::Transform3d> poses_;
  std::vector<Eigen::Vector3d> centres_;
  std::vector<double> radii_;  // bounding spheres
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<Eigen::Vector3d> half_sizes_;
};

// The links of the lower body against the boxes.
class RobotBoxCollision {
 public:
  RobotBoxCollision(const robot::Robot& robot, const Scene& scene);
  const BoxObstacles& boxes() const { return boxes_; }
  // Does one of `links` (robot::Link values; empty: every link) meet a box in `frames`?
  bool collides(const robot::BodyFrames& frames, const std::vector<int>& links = {}) const;

  // collides(frames) over the configurations of one motion, in order, with a lower bound of each
  // (link, box) distance carried from one configuration to the next, less the most the link
  // moved since (robot::LinkTravel); a pair whose carried bound fails gets the bound of the
  // link's ball against the box, and only a pair that one fails for gets FCL (as collides). The
  // answer is collides(frames)'s at every configuration: a pair provably kSlack apart is not
  // touching for FCL either.
  class Sweep {
   public:
    Sweep(const robot::Robot& robot, const RobotBoxCollision& collision);
    bool collides(const robot::BodyFrames& frames);

   private:
    const RobotBoxCollision* collision_;
    robot::LinkTravel travel_;
    std::vector<double> lower_;  // [link * boxes + box]: a lower bound at the previous configuration
    bool stale_ = false;         // a collision ended the previous call
  };

 private:
  BoxObstacles boxes_;
  std::array<std::shared_ptr<fcl::CollisionGeometryd>, robot::kLinks> geometry_;
  std::array<robot::Pose, robot::kLinks> offset_;
};

// The body frames of the robot standing on `support` in the via-point posture Q_support (the
// first sample of a downward half-step), in the world.
robot::BodyFrames standing_frames(const robot::Robot& robot, const Footprint& support);
// The same frames moved from the frame of a walk that starts on `start` at the world origin
// (wpg::make_walk) into the world.
robot::BodyFrames to_world(const Footprint& start, const robot::BodyFrames& frames);

}  // namespace footlab::planners::scene
