#include "bounds/leg_model.hpp"

#include <cmath>
#include <limits>

namespace footlab::bounds {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

const Vector3d kUp(0, 0, 1);

// The thigh's frame in the zero pose: e1 down, e2 = +y (knee axis), e3 = e1 x e2 = +x.
Matrix3d zero_pose_frame() {
  Matrix3d r;
  r.col(0) = Vector3d(0, 0, -1);
  r.col(1) = Vector3d(0, 1, 0);
  r.col(2) = r.col(0).cross(r.col(1));
  return r;
}

Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }
Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

Matrix3d frame(const Vector3d& e1, const Vector3d& e2) {
  Matrix3d r;
  r.col(0) = e1;
  r.col(1) = e2;
  r.col(2) = e1.cross(e2);
  return r;
}

}  // namespace

double leg_tilt(const Vector3d& L) { return std::acos(std::clamp(-L.z() / L.norm(), -1.0, 1.0)); }

double knee_angle(const Parameters& p, const Vector3d& L) {
  const double s = L.norm() / (2 * p.l);
  if (s > 1) return std::numeric_limits<double>::quiet_NaN();
  return 2 * std::asin(s);
}

bool within_restrictions(const Parameters& p, const LegConfiguration& c) {
  const double lambda = knee_angle(p, c.L);
  return leg_tilt(c.L) <= p.gamma_max && lambda >= p.lambda_min && lambda <= p.lambda_max;
}

std::optional<LegPoses> inverse_kinematics(const Parameters& p, const LegConfiguration& c) {
  const double d = c.L.norm();
  if (!(d > 0 && d < 2 * p.l)) return std::nullopt;
  const Vector3d axis = c.L / d;
  const Vector3d F(std::cos(c.theta), std::sin(c.theta), 0);
  // The unit vector of the leg plane orthogonal to L, on the side of +F.
  const Vector3d side_raw = F - F.dot(axis) * axis;
  if (side_raw.norm() < 1e-9) return std::nullopt;
  const Vector3d side = side_raw.normalized();
  const double height = std::sqrt(p.l * p.l - d * d / 4);
  const Vector3d knee = c.L / 2 + height * side;
  // Knee axis: normal to the leg plane, oriented so that it is +y in the zero pose (L down, F = +x).
  const Vector3d n = side.cross(axis).normalized();

  LegPoses poses;
  poses.thigh.o = Vector3d::Zero();
  poses.thigh.R = frame(knee / p.l, n);
  poses.calf.o = knee;
  poses.calf.R = frame((c.L - knee) / p.l, n);
  poses.foot.o = c.L;
  poses.foot.R.col(0) = F;
  poses.foot.R.col(1) = kUp.cross(F);
  poses.foot.R.col(2) = kUp;
  return poses;
}

JointAngles joint_angles(const LegPoses& poses) {
  const Matrix3d r0 = zero_pose_frame();
  JointAngles q;
  const Vector3d hip = (poses.thigh.R * r0.transpose()).eulerAngles(2, 0, 1);  // Rz Rx Ry
  q.hip_yaw = hip[0];
  q.hip_roll = hip[1];
  q.hip_pitch = hip[2];
  const Matrix3d knee = poses.thigh.R.transpose() * poses.calf.R;  // Ry(knee)
  q.knee = std::atan2(knee(0, 2), knee(0, 0));
  // The foot's frame relative to the calf's, in foot coordinates: R_F = R_C r0^T Ry(p) Rx(r).
  const Matrix3d ankle = r0 * poses.calf.R.transpose() * poses.foot.R;
  q.ankle_pitch = std::atan2(-ankle(2, 0), ankle(0, 0));
  q.ankle_roll = std::atan2(-ankle(1, 2), ankle(1, 1));
  return q;
}

LegPoses forward_kinematics(const Parameters& p, const JointAngles& q) {
  const Matrix3d r0 = zero_pose_frame();
  LegPoses poses;
  poses.thigh.R = rot_z(q.hip_yaw) * rot_x(q.hip_roll) * rot_y(q.hip_pitch) * r0;
  poses.thigh.o = Vector3d::Zero();
  poses.calf.R = poses.thigh.R * rot_y(q.knee);
  poses.calf.o = poses.thigh.apply(Vector3d(p.l, 0, 0));
  poses.foot.R = poses.calf.R * r0.transpose() * rot_y(q.ankle_pitch) * rot_x(q.ankle_roll);
  poses.foot.o = poses.calf.apply(Vector3d(p.l, 0, 0));
  return poses;
}

std::array<BodySphere, 5> leg_spheres(const Parameters& p) {
  return {{
      {Body::thigh, Vector3d::Zero(), p.r_T, "thigh sphere at the hip"},
      {Body::thigh, Vector3d(p.l, 0, 0), p.r_T, "thigh sphere at the knee"},
      {Body::calf, Vector3d::Zero(), p.r_C, "calf sphere at the knee"},
      {Body::calf, Vector3d(p.l, 0, 0), p.r_C, "calf sphere at the ankle"},
      {Body::foot, Vector3d::Zero(), p.r_F, "foot sphere"},
  }};
}

}  // namespace footlab::bounds
