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
void set_leg_frames(BodyFrames& frames, Side side, const LegFrames& leg);  // that leg's 3 links
// A leg's 6 angles out of, and into, the 12 of both legs (inline: they run per sample).
inline LegAngles leg_angles(const JointVector& q, Side side) {
  LegAngles leg;
  for (int j = 0; j < kLegJoints; ++j) leg[j] = q[joint_index(side, j)];
  return leg;
}
inline void set_leg_angles(JointVector& q, Side side, const LegAngles& leg) {
  for (int j = 0; j < kLegJoints; ++j) q[joint_index(side, j)] = leg[j];
}

// World positions and masses of the 7 point masses (the input of the multibody ZMP).
struct MassPoints {
  std::array<Eigen::Vector3d, kLinks> position;
  std::array<double, kLinks> mass;
};
MassPoints mass_points(const Robot& robot, const BodyFrames& frames);

// Signed distance to the nearest joint limit over q0..q11 (negative beyond a limit): JL of §3.1.
double joint_limit_distance(const Robot& robot, const JointVector& q);

// How far any point of each link's collision shape (link_geometry) moved between consecutive
// configurations of one motion: for a shape of centre c, rotation R and bounding radius r, at
// most |c' - c| + r |R' - R|_F (a point y of the shape moves by (c' - c) + (R' - R)(y - c), and
// |(R' - R) v| <= |R' - R|_F |v|). A lower bound of a distance to the link, less that much, stays
// a lower bound at the next configuration: the carried bounds of SelfCollision::Sweep and of
// scene::RobotBoxCollision::Sweep.
class LinkTravel {
 public:
  explicit LinkTravel(const Robot& robot);
  // The configuration after the previous one: each link's bound (+infinity at the first).
  const std::array<double, kLinks>& next(const BodyFrames& frames);
  // The shape's centre at the last configuration, and its bounding radius.
  const Eigen::Vector3d& centre(int link) const { return centre_[link]; }
  double radius(int link) const { return radius_[link]; }

 private:
  std::array<Eigen::Vector3d, kLinks> offset_;  // shape centre in the link frame
  std::array<double, kLinks> radius_;
  bool started_ = false;
  std::array<Eigen::Vector3d, kLinks> centre_;
  std::array<Eigen::Matrix3d, kLinks> rotation_;
  std::array<double, kLinks> moved_;
};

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

  // min_distance over the configurations of one motion, in order (the samples of a trajectory),
  // with a third bound that needs no geometry per pair: a pair's lower bound at the previous
  // configuration minus the most any point of either link moved since (LinkTravel), which stays
  // a lower bound of the distance. Only pairs that bound fails for get distance_lower_bound, and
  // only pairs that one fails for get FCL; the result is the same as min_distance's at every
  // configuration.
  class Sweep {
   public:
    explicit Sweep(const SelfCollision& collision);
    // min(bound, the distances of this configuration's pairs), as min_distance(frames, bound).
    double min_distance(const BodyFrames& frames, double bound);

   private:
    const SelfCollision* collision_;
    LinkTravel travel_;
    std::vector<double> lower_;  // per pair: a lower bound of its distance at the previous one
  };

 private:
  struct Shapes;
  const Robot* robot_;
  // Below the lower bound by more than this, a pair is provably not the minimum (rounding and
  // FCL's tolerance).
  static constexpr double kSlack = 1e-5;  // m
  std::unique_ptr<Shapes> shapes_;
  std::vector<std::pair<int, int>> pairs_;
};

}  // namespace footlab::planners::robot
