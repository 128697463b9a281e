#pragma once
// The two direct baselines of the swept-volume approximation, both with FCL on the robot's
// collision shapes (capsule shins, box feet) at every sample of the transition:
//  - ThesisDirectDistance: "the normal evaluation of C_z(p)" of §5.1.2, the distance from p to
//    every body at every sample, one narrow-phase query each;
//  - BroadphaseDirectDistance: the same bodies in FCL's dynamic AABB tree, one broad-phase
//    distance query that prunes the bodies far from p.
// Both return the (unsigned) distance minus the margin: inside a body FCL reports 0, so the
// value is -margin there; the sign is that of SweptDistance everywhere.
#include <memory>

#include "planners/discrete/swept_direct.hpp"

namespace footlab::planners::discrete {

class ThesisDirectDistance {
 public:
  explicit ThesisDirectDistance(const LowerLegSweep& sweep, double margin = kThesisMargin);
  ~ThesisDirectDistance();
  double operator()(const Eigen::Vector3d& p) const;  // p in the left support foot's frame

 private:
  struct Bodies;
  std::unique_ptr<Bodies> bodies_;
  double margin_;
};

class BroadphaseDirectDistance {
 public:
  explicit BroadphaseDirectDistance(const LowerLegSweep& sweep, double margin = kThesisMargin);
  ~BroadphaseDirectDistance();
  double operator()(const Eigen::Vector3d& p) const;  // not thread-safe (FCL's manager)

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
  double margin_;
};

}  // namespace footlab::planners::discrete
