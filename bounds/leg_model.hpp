#pragma once
// The generic 6-DOF leg of Fig. 4.8 (§4.3.3): hip (yaw, roll, pitch) at the origin, knee
// (pitch), ankle (pitch, roll); thigh and calf of length l, each the union of two spheres and a
// cylinder of radius r_T (thigh) or r_C (calf); the foot a sphere of radius r_F centred at the
// ankle and kept horizontal. A configuration is (L, theta): L the vector from the hip to the
// ankle, theta the yaw of the foot direction F = (cos theta, sin theta, 0).
//
// The inverse kinematics is analytic: the knee lies in the plane of L and F (the main axis of
// the foot is in the plane of hip, knee and ankle), on the side of +F, at distance l from both
// hip and ankle. Body frames (columns of R, origin o; a body point b is at o + R b):
//   thigh: o = hip, e1 = (knee - hip)/l, e2 = the knee axis n (normal to the leg plane),
//   calf:  o = knee, e1 = (ankle - knee)/l, e2 = n,
//   foot:  o = ankle, e1 = F, e3 = vertical;
// with e3 = e1 x e2 for thigh and calf. Sphere centres: (0,0,0) and (l,0,0) for thigh and
// calf, (0,0,0) for the foot. The zero pose (all joints 0) is the straight leg pointing down,
// knee axis +y, foot along +x; see docs/bounds.md.
#include <array>
#include <optional>

#include <Eigen/Dense>

#include "bounds/parameters.hpp"

namespace footlab::bounds {

struct LegConfiguration {
  Eigen::Vector3d L = Eigen::Vector3d(0, 0, -0.5);
  double theta = 0;
};

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& body_point) const { return o + R * body_point; }
};

enum class Body { thigh, calf, foot };

struct LegPoses {
  Pose thigh, calf, foot;
  const Pose& of(Body b) const { return b == Body::thigh ? thigh : b == Body::calf ? calf : foot; }
};

// Joint values of the chain: hip R = Rz(yaw) Rx(roll) Ry(pitch), knee Ry(knee) about the thigh's
// e2, ankle Ry(pitch) Rx(roll) in the foot's frame.
struct JointAngles {
  double hip_yaw = 0, hip_roll = 0, hip_pitch = 0, knee = 0, ankle_pitch = 0, ankle_roll = 0;
};

// gamma: the angle between the downward vertical and L; lambda: the knee angle,
// ||L|| = 2 l sin(lambda/2) (lambda = pi is the straight leg).
double leg_tilt(const Eigen::Vector3d& L);
double knee_angle(const Parameters& p, const Eigen::Vector3d& L);  // NaN if ||L|| > 2l

// gamma <= gamma_max and lambda_min <= lambda <= lambda_max (§4.3.3).
bool within_restrictions(const Parameters& p, const LegConfiguration& c);

// The analytic inverse kinematics; nullopt if L is out of reach (||L|| >= 2l or 0) or if F is
// parallel to L (the leg plane undefined).
std::optional<LegPoses> inverse_kinematics(const Parameters& p, const LegConfiguration& c);

// Joint values giving `poses` (the chain is consistent with the body frames above) and back.
JointAngles joint_angles(const LegPoses& poses);
LegPoses forward_kinematics(const Parameters& p, const JointAngles& q);

// A sphere of a body: centre in body coordinates and radius.
struct BodySphere {
  Body body;
  Eigen::Vector3d centre;
  double radius;
  const char* name;
};
std::array<BodySphere, 5> leg_spheres(const Parameters& p);  // (4.50)-(4.54) order

}  // namespace footlab::bounds
