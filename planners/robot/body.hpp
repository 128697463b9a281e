#pragma once
// The whole lower body in one configuration: the waist pose and the 12 joint angles give the
// frames of its 7 links, the positions of its point masses, and (with FCL) the smallest
// distance between two links that are not adjacent in the kinematic tree (SC of §3.1).
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "planners/robot/kinematics.hpp"

namespace footlab::planners::robot {

using JointVector = std::array<double, kJoints>;  // q0..q11

enum Link { waist = 0, right_thigh, right_shin, right_foot, left_thigh, left_shin, left_foot, kLinks };
const char* link_name(int link);

struct BodyFrames {
  std::array<Pose, kLinks> link;
};

BodyFrames body_frames(const Robot& robot, const Pose& waist, const JointVector& q);
LegAngles leg_angles(const JointVector& q, Side side);
void set_leg_angles(JointVector& q, Side side, const LegAngles& leg);

// World positions and masses of the 7 point masses (the input of the multibody ZMP).
struct MassPoints {
  std::array<Eigen::Vector3d, kLinks> position;
  std::array<double, kLinks> mass;
};
MassPoints mass_points(const Robot& robot, const BodyFrames& frames);

// Signed distance to the nearest joint limit over q0..q11 (negative beyond a limit): JL of §3.1.
double joint_limit_distance(const Robot& robot, const JointVector& q);

// Self-collision distances between the non-adjacent link pairs, with FCL.
class SelfCollision {
 public:
  explicit SelfCollision(const Robot& robot);
  ~SelfCollision();
  SelfCollision(const SelfCollision&) = delete;
  SelfCollision& operator=(const SelfCollision&) = delete;

  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  // min over the pairs of their distance (<= 0 when two links intersect), or `bound` if every
  // pair is provably at least `bound` apart (distance_lower_bound prunes exact queries that cannot
  // go below it). With the default bound the result is the exact minimum.
  double min_distance(const BodyFrames& frames, double bound = 1e9) const;
  double pair_distance(const BodyFrames& frames, int a, int b) const;  // FCL, signed
  // A cheap lower bound of pair_distance: bounding spheres and separating axes.
  double distance_lower_bound(const BodyFrames& frames, int a, int b) const;

 private:
  struct Shapes;
  std::unique_ptr<Shapes> shapes_;
  std::vector<std::pair<int, int>> pairs_;
};

}  // namespace footlab::planners::robot
