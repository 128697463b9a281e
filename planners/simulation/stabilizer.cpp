#include "planners/simulation/stabilizer.hpp"

#include <algorithm>
#include <cmath>

#include "planners/wpg/feasibility.hpp"

namespace footlab::planners::simulation {

namespace {

constexpr int kAnklePitch = 4, kAnkleRoll = 5;  // a leg's joints (the robot file's order)

// A point of the floor (world x, y) in the foot frame's x, y (the sole's face).
Eigen::Vector2d to_sole(const robot::Pose& sole, const Eigen::Vector2d& p) {
  return (sole.R.transpose() * (Eigen::Vector3d(p.x(), p.y(), sole.p.z()) - sole.p)).head<2>();
}
Eigen::Vector2d to_world(const robot::Pose& sole, const Eigen::Vector2d& local) {
  return sole.apply(Eigen::Vector3d(local.x(), local.y(), 0)).head<2>();
}

// The point clamped into the foot box's outline less the margin (in the foot frame).
Eigen::Vector2d clamp_into_sole(const robot::Robot& robot, const Eigen::Vector2d& local, double margin) {
  const robot::Box& b = robot.foot_box;
  const Eigen::Vector2d half = (b.size.head<2>() / 2 - Eigen::Vector2d(margin, margin)).cwiseMax(0.0);
  return local.cwiseMax(b.centre.head<2>() - half).cwiseMin(b.centre.head<2>() + half);
}

}  // namespace

StabilizerReference stabilizer_reference(const robot::Robot& robot, const PlannedMotion& motion, DesiredZmp which) {
  StabilizerReference r;
  std::vector<wpg::Sample> times(motion.samples.size());  // wpg::multibody_zmp reads their times
  std::vector<robot::BodyFrames> frames;
  for (std::size_t i = 0; i < motion.samples.size(); ++i) {
    const PlannedSample& s = motion.samples[i];
    times[i].t = s.t;
    frames.push_back(robot::body_frames(robot, s.waist, s.q));
    r.support.push_back({frames.back().link[robot::right_foot].p.z() < kPlannedSupportHeight,
                         frames.back().link[robot::left_foot].p.z() < kPlannedSupportHeight});
    if (which == DesiredZmp::planned) r.zmp.push_back(s.zmp);
  }
  if (which == DesiredZmp::multibody) r.zmp = wpg::multibody_zmp(robot, times, frames);
  return r;
}

std::array<Eigen::Vector2d, 2> desired_cops(const robot::Robot& robot, double margin,
                                            const std::array<robot::Pose, 2>& sole, const std::array<bool, 2>& support,
                                            const Eigen::Vector2d& zmp) {
  const Eigen::Vector2d centre_local = robot.foot_box.centre.head<2>();
  std::array<Eigen::Vector2d, 2> centre, desired;
  for (int side = 0; side < 2; ++side) desired[side] = centre[side] = to_world(sole[side], centre_local);
  // The point of the supporting soles' centres (their segment in double support) nearest to the ZMP.
  Eigen::Vector2d nearest;
  if (support[0] && support[1]) {
    const Eigen::Vector2d d = centre[1] - centre[0];
    const double a = d.squaredNorm() > 0 ? std::clamp((zmp - centre[0]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    nearest = centre[0] + a * d;
  } else if (support[0] || support[1]) {
    nearest = centre[support[0] ? 0 : 1];
  } else {
    return desired;
  }
  for (int side = 0; side < 2; ++side) {
    if (!support[side]) continue;
    const Eigen::Vector2d local = to_sole(sole[side], centre[side] + (zmp - nearest));
    desired[side] = to_world(sole[side], clamp_into_sole(robot, local, margin));
  }
  return desired;
}

void AnkleStabilizer::step(const std::array<FootMeasurement, 2>& feet, const Eigen::Vector2d& zmp,
                           const std::array<bool, 2>& support, double dt) {
  const std::array<Eigen::Vector2d, 2> desired =
      desired_cops(robot_, gains_.cop_margin, {feet[0].sole, feet[1].sole}, support, zmp);
  const double decay = std::exp(-dt / gains_.relax_time);
  for (int side = 0; side < 2; ++side) {
    const FootMeasurement& f = feet[side];
    // The floor's moment on the foot about its desired CoP, (cop - desired) x (0, 0, f_z), in the
    // foot frame: x is the ankle roll's axis, y (to first order in the roll) the pitch's.
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    if (f.normal > 0) {
      const Eigen::Vector2d e = f.cop - desired[side];
      const Eigen::Vector3d world(e.y() * f.normal, -e.x() * f.normal, 0);
      moment = (f.sole.R.transpose() * world).head<2>();
    }
    // The damping at the foot's load: D with the robot's weight W on it, in proportion below it
    // down to light_load, so that a lightly loaded foot (a landing, a brief touch: its moment is at
    // most its load times the sole's half-length) flattens as fast as a loaded one.
    const double weight = robot_.total_mass() * robot_.gait.g;
    const double load = std::clamp(f.normal, std::min(gains_.light_load, weight), weight) / weight;
    // d(dq)/dt = a - dq / T with a = (tau_pitch / D_pitch, tau_roll / D_roll), constant over the
    // step: dq(t + dt) = a T + (dq(t) - a T) exp(-dt / T).
    const Eigen::Vector2d a(moment.y() / (load * gains_.pitch_damping), moment.x() / (load * gains_.roll_damping));
    const Eigen::Vector2d next = a * gains_.relax_time + (dq_[side] - a * gains_.relax_time) * decay;
    rate_[side] = (next - dq_[side]) / dt;
    dq_[side] = next;
  }
}

void AnkleStabilizer::correct(robot::JointVector& q_ref, robot::JointVector& dq_ref) const {
  for (robot::Side side : {robot::Side::right, robot::Side::left}) {
    const int s = static_cast<int>(side);
    const int pitch = robot::joint_index(side, kAnklePitch), roll = robot::joint_index(side, kAnkleRoll);
    q_ref[pitch] += dq_[s].x(), dq_ref[pitch] += rate_[s].x();
    q_ref[roll] += dq_[s].y(), dq_ref[roll] += rate_[s].y();
  }
}

}  // namespace footlab::planners::simulation
