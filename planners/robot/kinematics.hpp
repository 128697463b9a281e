#pragma once
// Forward and analytic inverse kinematics of one 6-joint leg (hip yaw, roll, pitch; knee
// pitch; ankle pitch, roll), the leg geometry of §4.3.3: hip, knee and ankle in one plane,
// the foot the end effector. Rotation axes: yaw about z, roll about x, pitch about y; a
// positive knee angle bends the knee forward.
#include <array>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "planners/robot/robot_model.hpp"

namespace footlab::planners::robot {

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& v) const { return R * v + p; }
  Pose operator*(const Pose& o) const { return {R * o.R, R * o.p + p}; }
};

Eigen::Matrix3d rot_x(double a);
Eigen::Matrix3d rot_y(double a);
Eigen::Matrix3d rot_z(double a);
// A horizontal pose: position (x, y, z) and yaw (the waist and the flat feet of §4.2).
Pose yaw_pose(double x, double y, double z, double yaw);

using LegAngles = std::array<double, kLegJoints>;

// The frames of the three links of one leg: thigh (at the hip centre, z down the thigh when
// straight), shin (at the knee), foot (at the sole centre, the foot's frame).
struct LegFrames {
  Pose thigh, shin, foot;
};

Eigen::Vector3d hip_position(const Robot& robot, Side side, const Pose& waist);
LegFrames leg_frames(const Robot& robot, Side side, const Pose& waist, const LegAngles& q);
Pose foot_pose(const Robot& robot, Side side, const Pose& waist, const LegAngles& q);  // FK

// Analytic inverse kinematics: the joint angles that put the sole of `side` at `foot` for the
// waist at `waist` (knee bent forward, |hip roll| < 90°), or nullopt when the ankle is out of
// the leg's reach or above the hip. Joint limits are not checked here (see JL in §3.1).
std::optional<LegAngles> leg_ik(const Robot& robot, Side side, const Pose& waist, const Pose& foot);

// A horizontal pose given by its position, yaw, and the yaw's cosine and sine (the waist and
// the flat feet of §4.2), the latter by polynomial_sincos (within 2 doubles of std::cos, sin).
struct YawPose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double yaw = 0, cos_yaw = 1, sin_yaw = 0;
  static YawPose at(double x, double y, double z, double yaw);
  Pose pose() const;
};

// leg_ik for the pattern generator's case (§4.2): waist pitch and roll zero, foot flat. The
// hip rotation is then Rz(yaw_f - yaw_w) Rx(-q5) Ry(-(q3 + q4)), so that q0 = yaw_f - yaw_w,
// q1 = -q5 and q2 = -(q3 + q4) (wrapped to [-pi, pi]) without the hip's three atan2. Equal to
// leg_ik of the same poses up to rounding.
std::optional<LegAngles> flat_leg_ik(const Robot& robot, Side side, const YawPose& waist, const YawPose& foot);
// The same for many poses (the samples of a trajectory): out[i] for waists[i] and feet[i],
// vectorised across poses with the best instruction set of the CPU (AVX-512F or AVX2 where it
// has them) or with the x86-64 baseline (SSE2); all give the same bits.
enum class Isa { best, baseline };
void flat_leg_ik(const Robot& robot, Side side, std::span<const YawPose> waists, std::span<const YawPose> feet,
                 std::span<std::optional<LegAngles>> out, Isa isa = Isa::best);
// The same with poses and angles stored field by field (the form the vectorised code works in,
// which the overload above gathers into and scatters from): pose i is (x[i], y[i], z[i]) with
// yaw[i], cos_yaw[i], sin_yaw[i]; joint j of leg i is q[j][i], and reachable[i] says whether
// leg i has a solution (its angles are then those of flat_leg_ik; otherwise meaningless).
struct YawPoseFields {
  const double *x, *y, *z, *yaw, *cos_yaw, *sin_yaw;
};
struct LegAngleFields {
  std::array<double*, kLegJoints> q;
  bool* reachable;
};
void flat_leg_ik(const Robot& robot, Side side, const YawPoseFields& waists, const YawPoseFields& feet,
                 std::size_t n, const LegAngleFields& out, Isa isa = Isa::best);
bool has_avx2();  // does the CPU have AVX2 (Isa::best then uses it)?
bool has_avx512();  // AVX-512F (Isa::best then uses it, 8 poses per instruction: the same bits)
// cos_yaw and sin_yaw of every pose from its yaw (polynomial_sincos, as YawPose::at), vectorised
// across poses like flat_leg_ik; and the same for yaws in an array.
void set_cos_sin(std::span<YawPose> poses, Isa isa = Isa::best);
void cos_sin(const double* yaw, std::size_t n, double* cos_yaw, double* sin_yaw, Isa isa = Isa::best);

// Baseline for the benchmark: Newton-Raphson on FK with a finite-difference Jacobian, from
// `start`; nullopt when it does not converge to `tolerance` within `max_iterations`.
std::optional<LegAngles> numeric_leg_ik(const Robot& robot, Side side, const Pose& waist,
                                        const Pose& foot, const LegAngles& start,
                                        double tolerance = 1e-12, int max_iterations = 50);

// Pose error: |Δp| + |rotation angle of R_a^T R_b|.
double pose_distance(const Pose& a, const Pose& b);

}  // namespace footlab::planners::robot
