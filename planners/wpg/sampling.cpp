#include "planners/wpg/sampling.hpp"

#include <cmath>
#include <limits>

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
  // Yaws stay constant over long stretches (the support foot; the swing foot before and after
  // its yaw ramp; the waist during an upward half-step, eq. 4.15): a rotation is recomputed
  // only when its yaw changes, which saves cos/sin without changing a bit of the result.
  struct CachedYaw {
    double yaw = std::numeric_limits<double>::quiet_NaN();  // unequal to every yaw
    Eigen::Matrix3d R;
    const Eigen::Matrix3d& at(double y) {
      if (y != yaw) yaw = y, R = robot::rot_z(y);
      return R;
    }
  } waist_yaw, foot_yaw[2];
  for (std::size_t i = 0; i <= n + 1; ++i) {
    double t = t_begin + static_cast<double>(i) * dt;
    if (i == n + 1) {
      if (t_end - out.back().t < 1e-9 * dt) break;
      t = t_end;
    }
    Sample s;
    s.t = t;
    s.state = seq.at(t);
    const robot::Pose waist{waist_yaw.at(s.state.waist_yaw), {s.state.com.x(), s.state.com.y(), robot.gait.waist_height}};
    for (Side side : {Side::right, Side::left}) {
      const Eigen::Vector4d& f = s.state.foot[static_cast<int>(side)];
      const robot::Pose foot{foot_yaw[static_cast<int>(side)].at(f[3]), f.head<3>()};
      const auto leg = robot::leg_ik(robot, side, waist, foot);
      if (!leg) {
        s.reachable = false;
        continue;
      }
      robot::set_leg_angles(s.q, side, *leg);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace footlab::planners::wpg
