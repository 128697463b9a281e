#include "planners/robot/kinematics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace footlab::planners::robot {

Eigen::Matrix3d rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}
Eigen::Matrix3d rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}
Eigen::Matrix3d rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

Pose yaw_pose(double x, double y, double z, double yaw) { return {rot_z(yaw), {x, y, z}}; }

Eigen::Vector3d hip_position(const Robot& robot, Side side, const Pose& waist) {
  return waist.apply({0, lateral_sign(side) * robot.legs.hip_offset_y, -robot.legs.hip_offset_z});
}

LegFrames leg_frames(const Robot& robot, Side side, const Pose& waist, const LegAngles& q) {
  const LegGeometry& L = robot.legs;
  LegFrames f;
  f.thigh.R = waist.R * rot_z(q[0]) * rot_x(q[1]) * rot_y(q[2]);
  f.thigh.p = hip_position(robot, side, waist);
  f.shin.R = f.thigh.R * rot_y(q[3]);
  f.shin.p = f.thigh.apply({0, 0, -L.thigh_length});
  const Eigen::Matrix3d ankle_R = f.shin.R * rot_y(q[4]) * rot_x(q[5]);
  const Eigen::Vector3d ankle = f.shin.apply({0, 0, -L.shin_length});
  f.foot.R = ankle_R;
  f.foot.p = ankle + ankle_R * Eigen::Vector3d(0, 0, -L.ankle_height);
  return f;
}

Pose foot_pose(const Robot& robot, Side side, const Pose& waist, const LegAngles& q) {
  return leg_frames(robot, side, waist, q).foot;
}

// Derivation (docs/wpg.md): with r the hip seen from the ankle in the foot frame,
// r = Rx(-q5) Ry(-q4) (-a sin q3, 0, a cos q3 + b); hence the knee from |r|, the ankle roll
// from (r_y, r_z), the ankle pitch from the angle of r in the foot's sagittal plane, and the
// hip's Rz(q0) Rx(q1) Ry(q2) = R_w^T R_f Rx(q5)^T Ry(q3 + q4)^T.
std::optional<LegAngles> leg_ik(const Robot& robot, Side side, const Pose& waist, const Pose& foot) {
  const double a = robot.legs.thigh_length, b = robot.legs.shin_length;
  const Eigen::Vector3d ankle = foot.p + robot.legs.ankle_height * foot.R.col(2);
  const Eigen::Vector3d r = foot.R.transpose() * (hip_position(robot, side, waist) - ankle);
  const double cos_knee = (r.squaredNorm() - a * a - b * b) / (2 * a * b);
  if (!(cos_knee <= 1.0 && cos_knee >= -1.0) || !(r.z() > 0)) return std::nullopt;
  const double r_yz = std::sqrt(r.y() * r.y() + r.z() * r.z());
  const double sin_knee = std::sqrt(1 - cos_knee * cos_knee);  // q3 in [0, pi]
  LegAngles q{};
  q[3] = std::acos(cos_knee);
  q[5] = std::atan2(r.y(), r.z());
  q[4] = std::atan2(-a * sin_knee, a * cos_knee + b) - std::atan2(r.x(), r_yz);
  // hip = R_w^T R_f Rx(-q5) Ry(-(q3 + q4)), with cos q5 = r_z / r_yz and sin q5 = r_y / r_yz.
  const double c5 = r.z() / r_yz, s5 = r.y() / r_yz, phi = q[3] + q[4];
  const double cp = std::cos(phi), sp = std::sin(phi);
  Eigen::Matrix3d ankle_inv;  // Rx(-q5) * Ry(-phi)
  ankle_inv << cp, 0, -sp, s5 * sp, c5, s5 * cp, c5 * sp, -s5, c5 * cp;
  const Eigen::Matrix3d hip = waist.R.transpose() * foot.R * ankle_inv;
  q[0] = std::atan2(-hip(0, 1), hip(1, 1));
  q[1] = std::atan2(hip(2, 1), std::sqrt(hip(0, 1) * hip(0, 1) + hip(1, 1) * hip(1, 1)));
  q[2] = std::atan2(-hip(2, 0), hip(2, 2));
  return q;
}

double pose_distance(const Pose& a, const Pose& b) {
  const Eigen::Matrix3d d = a.R.transpose() * b.R;
  const double c = std::clamp((d.trace() - 1) / 2, -1.0, 1.0);
  // acos loses precision near 0: use the skew part for small angles.
  const Eigen::Vector3d w(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  const double angle = std::atan2(w.norm() / 2, c);
  return (a.p - b.p).norm() + angle;
}

namespace {
Eigen::Matrix<double, 6, 1> pose_residual(const Pose& target, const Pose& current) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.p - current.p;
  const Eigen::Matrix3d d = target.R * current.R.transpose();
  e.tail<3>() = 0.5 * Eigen::Vector3d(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  return e;
}
}  // namespace

std::optional<LegAngles> numeric_leg_ik(const Robot& robot, Side side, const Pose& waist,
                                        const Pose& foot, const LegAngles& start, double tolerance,
                                        int max_iterations) {
  LegAngles q = start;
  constexpr double h = 1e-7;
  for (int it = 0; it < max_iterations; ++it) {
    const Pose current = foot_pose(robot, side, waist, q);
    const Eigen::Matrix<double, 6, 1> e = pose_residual(foot, current);
    if (e.norm() < tolerance) return q;
    Eigen::Matrix<double, 6, 6> J;
    for (int j = 0; j < kLegJoints; ++j) {
      LegAngles qh = q;
      qh[j] += h;
      J.col(j) = -pose_residual(foot, foot_pose(robot, side, waist, qh)) / h + e / h;
    }
    const Eigen::Matrix<double, 6, 1> dq = J.partialPivLu().solve(e);
    for (int j = 0; j < kLegJoints; ++j) q[j] += dq[j];
  }
  return std::nullopt;
}

}  // namespace footlab::planners::robot
