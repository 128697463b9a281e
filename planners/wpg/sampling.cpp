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
    out.push_back(Sample{t, seq.at(t)});
  }
  solve_ik(robot, out);
  return out;
}

void solve_ik(const robot::Robot& robot, std::vector<Sample>& out) {
  // The waist and feet poses of every sample (cos and sin of their yaws vectorised across
  // samples), then the IK of each leg over all samples at once.
  std::vector<robot::YawPose> waists(out.size()), feet(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    waists[i].p = {out[i].state.com.x(), out[i].state.com.y(), robot.gait.waist_height};
    waists[i].yaw = out[i].state.waist_yaw;
  }
  robot::set_cos_sin(waists);
  std::vector<std::optional<robot::LegAngles>> legs(out.size());
  for (Side side : {Side::right, Side::left}) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Eigen::Vector4d& f = out[i].state.foot[static_cast<int>(side)];
      feet[i].p = f.head<3>();
      feet[i].yaw = f[3];
    }
    robot::set_cos_sin(feet);
    robot::flat_leg_ik(robot, side, waists, feet, legs);
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (legs[i]) robot::set_leg_angles(out[i].q, side, *legs[i]);
      else out[i].reachable = false;
    }
  }
}

}  // namespace footlab::planners::wpg
