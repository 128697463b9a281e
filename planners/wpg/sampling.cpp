#include "planners/wpg/sampling.hpp"

#include <cmath>

namespace footlab::planners::wpg {

robot::Pose waist_pose(const robot::Robot& robot, const State& s) {
  return robot::yaw_pose(s.com.x(), s.com.y(), robot.gait.waist_height, s.waist_yaw);
}

robot::Pose foot_pose(const State& s, Side side) {
  const Eigen::Vector4d& f = s.foot[static_cast<int>(side)];
  return robot::yaw_pose(f[0], f[1], f[2], f[3]);
}

std::vector<Sample> sample(const robot::Robot& robot, const Sequence& seq, double dt, double t_begin,
                           double t_end) {
  if (t_end < 0) t_end = seq.duration();
  const std::size_t n = static_cast<std::size_t>(std::floor((t_end - t_begin) / dt + 1e-9));
  std::vector<Sample> out;
  out.reserve(n + 2);
  for (std::size_t i = 0; i <= n + 1; ++i) {
    double t = t_begin + static_cast<double>(i) * dt;
    if (i == n + 1) {
      if (t_end - out.back().t < 1e-9 * dt) break;
      t = t_end;
    }
    Sample& s = out.emplace_back();
    s.t = t;
    s.state = seq.at(t);
  }
  // The waist and feet poses of every sample, then the IK of each leg over all samples at once.
  // Yaws stay constant over long stretches (the support foot; the swing foot before and after
  // its yaw ramp; the waist during an upward half-step, eq. 4.15): cos and sin of a yaw are
  // recomputed only when it changes.
  auto yaw_poses = [&](auto position_and_yaw) {
    std::vector<robot::YawPose> poses(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Eigen::Vector4d p = position_and_yaw(out[i].state);
      if (i > 0 && p[3] == poses[i - 1].yaw) poses[i] = poses[i - 1], poses[i].p = p.head<3>();
      else poses[i] = robot::YawPose::at(p[0], p[1], p[2], p[3]);
    }
    return poses;
  };
  const std::vector<robot::YawPose> waists = yaw_poses([&](const State& s) {
    return Eigen::Vector4d(s.com.x(), s.com.y(), robot.gait.waist_height, s.waist_yaw);
  });
  std::vector<std::optional<robot::LegAngles>> legs(out.size());
  for (Side side : {Side::right, Side::left}) {
    const std::vector<robot::YawPose> feet = yaw_poses([&](const State& s) { return s.foot[static_cast<int>(side)]; });
    robot::flat_leg_ik(robot, side, waists, feet, legs);
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (legs[i]) robot::set_leg_angles(out[i].q, side, *legs[i]);
      else out[i].reachable = false;
    }
  }
  return out;
}

}  // namespace footlab::planners::wpg
