#include "planners/robot/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "planners/robot/polynomial_atan2.hpp"
#include "planners/robot/polynomial_sincos.hpp"
#include "support/error.hpp"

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

YawPose YawPose::at(double x, double y, double z, double yaw) {
  const SinCos sc = polynomial_sincos(yaw);  // the same bits as set_cos_sin
  return {{x, y, z}, yaw, sc.cos, sc.sin};
}

Pose YawPose::pose() const {
  Pose pose{Eigen::Matrix3d::Identity(), p};
  pose.R.topLeftCorner<2, 2>() << cos_yaw, -sin_yaw, sin_yaw, cos_yaw;
  return pose;
}

namespace {

// Derivation (docs/wpg.md): with r the hip seen from the ankle in the foot frame,
// r = Rx(-q5) Ry(-q4) (-a sin q3, 0, a cos q3 + b); hence the knee from |r|, the ankle roll
// from (r_y, r_z), and the ankle pitch q4 = alpha - beta, alpha the angle of (a cos q3 + b,
// -a sin q3) and beta that of (r_yz, r_x), r_yz = sqrt(r_y^2 + r_z^2), in the foot's sagittal
// plane: one atan2 of the angle difference, q4 in (-pi, pi]. Every angle is a polynomial_atan2
// (the knee's too, q3 = atan2(sin q3, cos q3) rather than acos), within 2 doubles of std::atan2.
// Unreachable when |cos q3| > 1 or r_z <= 0 (the angles are then meaningless).
struct KneeAndAnkle {
  double cos_knee, knee, ankle_pitch, ankle_roll;
};

inline KneeAndAnkle knee_and_ankle(double a, double b, double r_x, double r_y, double r_z) {
  const double cos_knee = (r_x * r_x + r_y * r_y + r_z * r_z - a * a - b * b) * (0.5 / (a * b));
  const double c = std::min(std::max(cos_knee, -1.0), 1.0);
  const double sin_knee = std::sqrt((1 - c) * (1 + c));  // q3 in [0, pi]
  const double r_yz = std::sqrt(r_y * r_y + r_z * r_z);
  const double u = a * c + b, v = -a * sin_knee;
  return {cos_knee, polynomial_atan2(sin_knee, c), polynomial_atan2(v * r_yz - u * r_x, u * r_yz + v * r_x),
          polynomial_atan2(r_y, r_z)};
}

bool reachable(double cos_knee, double r_z) { return cos_knee >= -1.0 && cos_knee <= 1.0 && r_z > 0; }

// x - 2 pi n in [-pi, pi].
double wrap_angle(double x) {
  constexpr double pi = std::numbers::pi;
  return std::abs(x) <= pi ? x : std::remainder(x, 2 * pi);
}

}  // namespace

// The hip's Rz(q0) Rx(q1) Ry(q2) = R_w^T R_f Rx(q5)^T Ry(q3 + q4)^T (docs/wpg.md).
std::optional<LegAngles> leg_ik(const Robot& robot, Side side, const Pose& waist, const Pose& foot) {
  const double a = robot.legs.thigh_length, b = robot.legs.shin_length;
  const Eigen::Vector3d ankle = foot.p + robot.legs.ankle_height * foot.R.col(2);
  const Eigen::Vector3d r = foot.R.transpose() * (hip_position(robot, side, waist) - ankle);
  const KneeAndAnkle k = knee_and_ankle(a, b, r.x(), r.y(), r.z());
  if (!reachable(k.cos_knee, r.z())) return std::nullopt;
  LegAngles q{};
  q[3] = k.knee, q[4] = k.ankle_pitch, q[5] = k.ankle_roll;
  // hip = R_w^T R_f Rx(-q5) Ry(-(q3 + q4)), with cos q5 = r_z / r_yz and sin q5 = r_y / r_yz.
  const double r_yz = std::sqrt(r.y() * r.y() + r.z() * r.z());
  const double c5 = r.z() / r_yz, s5 = r.y() / r_yz, phi = q[3] + q[4];
  const double cp = std::cos(phi), sp = std::sin(phi);
  Eigen::Matrix3d ankle_inv;  // Rx(-q5) * Ry(-phi)
  ankle_inv << cp, 0, -sp, s5 * sp, c5, s5 * cp, c5 * sp, -s5, c5 * cp;
  const Eigen::Matrix3d hip = waist.R.transpose() * foot.R * ankle_inv;
  q[0] = polynomial_atan2(-hip(0, 1), hip(1, 1));
  q[1] = polynomial_atan2(hip(2, 1), std::sqrt(hip(0, 1) * hip(0, 1) + hip(1, 1) * hip(1, 1)));
  q[2] = polynomial_atan2(-hip(2, 0), hip(2, 2));
  return q;
}

// With R_w^T R_f = Rz(psi), psi = yaw_f - yaw_w, the hip rotation of leg_ik is Rz(psi) Rx(-q5)
// Ry(-phi), phi = q3 + q4: its column 1 is (-sin psi cos q5, cos psi cos q5, -sin q5) and its row
// 2 is (cos q5 sin phi, -sin q5, cos q5 cos phi), and cos q5 > 0 (r_z > 0). So q0 = psi,
// q1 = -q5, q2 = -phi. Computed field by field in blocks, stage by stage: the stage of the three
// atan2 has no calls and no branches, so that the compiler vectorises it across poses; the
// rare wrap of q0 and q2 (std::remainder, a call) is a separate loop after it.
namespace {

constexpr std::size_t kBlock = 64;

[[gnu::always_inline]] inline void flat_leg_ik_fields(const Robot& robot, Side side, const YawPoseFields& w,
                                                      const YawPoseFields& f, std::size_t n,
                                                      const LegAngleFields& out) {
  const LegGeometry& L = robot.legs;
  const double a = L.thigh_length, b = L.shin_length, d_y = lateral_sign(side) * L.hip_offset_y;
  std::array<double, kBlock> rx, ry, rz, cos_knee, knee, pitch, roll, psi, phi;
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t m = std::min(kBlock, n - begin);
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t j = begin + i;
      // hip - ankle in the world: hip = p_w + Rz(yaw_w) (0, +-d_y, -d_z), ankle = p_f + (0, 0, h_a).
      const double dx = w.x[j] - w.sin_yaw[j] * d_y - f.x[j];
      const double dy = w.y[j] + w.cos_yaw[j] * d_y - f.y[j];
      rx[i] = f.cos_yaw[j] * dx + f.sin_yaw[j] * dy;
      ry[i] = f.cos_yaw[j] * dy - f.sin_yaw[j] * dx;
      rz[i] = w.z[j] - L.hip_offset_z - f.z[j] - L.ankle_height;
      psi[i] = f.yaw[j] - w.yaw[j];
    }
    for (std::size_t i = 0; i < m; ++i) {
      const KneeAndAnkle k = knee_and_ankle(a, b, rx[i], ry[i], rz[i]);
      cos_knee[i] = k.cos_knee, knee[i] = k.knee, pitch[i] = k.ankle_pitch, roll[i] = k.ankle_roll;
      phi[i] = -(k.knee + k.ankle_pitch);
    }
    for (std::size_t i = 0; i < m; ++i) psi[i] = wrap_angle(psi[i]), phi[i] = wrap_angle(phi[i]);
    // One loop per output field (the outputs may not alias the locals, so each vectorises).
    auto put = [&](double* to, const std::array<double, kBlock>& from) { std::copy_n(from.data(), m, to + begin); };
    for (std::size_t i = 0; i < m; ++i) out.q[1][begin + i] = -roll[i];
    put(out.q[0], psi), put(out.q[2], phi), put(out.q[3], knee), put(out.q[4], pitch), put(out.q[5], roll);
    for (std::size_t i = 0; i < m; ++i) out.reachable[begin + i] = reachable(cos_knee[i], rz[i]);
  }
}

// In blocks too: polynomial_sincos vectorised across the yaws.
[[gnu::always_inline]] inline void cos_sin_fields(const double* yaw, std::size_t n, double* c, double* s) {
  for (std::size_t i = 0; i < n; ++i) {
    const SinCos sc = polynomial_sincos(yaw[i]);
    c[i] = sc.cos, s[i] = sc.sin;
  }
}

// The same code compiled three times, for the x86-64 baseline (SSE2: 2 poses per instruction),
// for AVX2 (4 poses) and for AVX-512F (8 poses), chosen at run time. The same operations in the
// same order (no FMA: kinematics.cpp is compiled with -ffp-contract=off), hence the same bits
// (tests/planners/robot/kinematics_test.cpp runs the best one against the baseline).
void flat_leg_ik_baseline(const Robot& robot, Side side, const YawPoseFields& w, const YawPoseFields& f,
                          std::size_t n, const LegAngleFields& out) {
  flat_leg_ik_fields(robot, side, w, f, n, out);
}
[[gnu::target("avx2")]] void flat_leg_ik_avx2(const Robot& robot, Side side, const YawPoseFields& w,
                                               const YawPoseFields& f, std::size_t n, const LegAngleFields& out) {
  flat_leg_ik_fields(robot, side, w, f, n, out);
}
[[gnu::target("avx512f")]] void flat_leg_ik_avx512(const Robot& robot, Side side, const YawPoseFields& w,
                                                     const YawPoseFields& f, std::size_t n, const LegAngleFields& out) {
  flat_leg_ik_fields(robot, side, w, f, n, out);
}
void cos_sin_baseline(const double* yaw, std::size_t n, double* c, double* s) { cos_sin_fields(yaw, n, c, s); }
[[gnu::target("avx2")]] void cos_sin_avx2(const double* yaw, std::size_t n, double* c, double* s) {
  cos_sin_fields(yaw, n, c, s);
}
[[gnu::target("avx512f")]] void cos_sin_avx512(const double* yaw, std::size_t n, double* c, double* s) {
  cos_sin_fields(yaw, n, c, s);
}

// A block of poses field by field, gathered from YawPoses.
struct PoseBlock {
  std::array<double, kBlock> x, y, z, yaw, c, s;
  YawPoseFields gather(const YawPose* p, std::size_t m) {
    for (std::size_t i = 0; i < m; ++i) {
      x[i] = p[i].p.x(), y[i] = p[i].p.y(), z[i] = p[i].p.z();
      yaw[i] = p[i].yaw, c[i] = p[i].cos_yaw, s[i] = p[i].sin_yaw;
    }
    return {x.data(), y.data(), z.data(), yaw.data(), c.data(), s.data()};
  }
};

}  // namespace

void cos_sin(const double* yaw, std::size_t n, double* c, double* s, Isa isa) {
  if (isa == Isa::best && has_avx512()) cos_sin_avx512(yaw, n, c, s);
  else if (isa == Isa::best && has_avx2()) cos_sin_avx2(yaw, n, c, s);
  else cos_sin_baseline(yaw, n, c, s);
}

void set_cos_sin(std::span<YawPose> poses, Isa isa) {
  std::array<double, kBlock> yaw, c, s;
  for (std::size_t begin = 0; begin < poses.size(); begin += kBlock) {
    const std::size_t m = std::min(kBlock, poses.size() - begin);
    YawPose* p = poses.data() + begin;
    for (std::size_t i = 0; i < m; ++i) yaw[i] = p[i].yaw;
    cos_sin(yaw.data(), m, c.data(), s.data(), isa);
    for (std::size_t i = 0; i < m; ++i) p[i].cos_yaw = c[i], p[i].sin_yaw = s[i];
  }
}

bool has_avx2() { return __builtin_cpu_supports("avx2"); }
bool has_avx512() { return __builtin_cpu_supports("avx512f"); }

void flat_leg_ik(const Robot& robot, Side side, const YawPoseFields& waists, const YawPoseFields& feet, std::size_t n,
                 const LegAngleFields& out, Isa isa) {
  if (isa == Isa::best && has_avx512()) flat_leg_ik_avx512(robot, side, waists, feet, n, out);
  else if (isa == Isa::best && has_avx2()) flat_leg_ik_avx2(robot, side, waists, feet, n, out);
  else flat_leg_ik_baseline(robot, side, waists, feet, n, out);
}

void flat_leg_ik(const Robot& robot, Side side, std::span<const YawPose> waists, std::span<const YawPose> feet,
                 std::span<std::optional<LegAngles>> out, Isa isa) {
  if (waists.size() != out.size() || feet.size() != out.size()) throw InternalError("flat_leg_ik: sizes differ");
  PoseBlock w, f;
  std::array<std::array<double, kBlock>, kLegJoints> q;
  std::array<bool, kBlock> ok;
  LegAngleFields angles{{}, ok.data()};
  for (int j = 0; j < kLegJoints; ++j) angles.q[j] = q[j].data();
  for (std::size_t begin = 0; begin < out.size(); begin += kBlock) {
    const std::size_t m = std::min(kBlock, out.size() - begin);
    flat_leg_ik(robot, side, w.gather(waists.data() + begin, m), f.gather(feet.data() + begin, m), m, angles, isa);
    for (std::size_t i = 0; i < m; ++i) {
      if (ok[i]) out[begin + i] = LegAngles{q[0][i], q[1][i], q[2][i], q[3][i], q[4][i], q[5][i]};
      else out[begin + i].reset();
    }
  }
}

std::optional<LegAngles> flat_leg_ik(const Robot& robot, Side side, const YawPose& waist, const YawPose& foot) {
  std::optional<LegAngles> q;
  flat_leg_ik(robot, side, {&waist, 1}, {&foot, 1}, {&q, 1});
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
