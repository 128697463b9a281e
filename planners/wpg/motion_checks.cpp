#include "planners/wpg/motion_checks.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace footlab::planners::wpg {

CentralZmpCheck central_zmp_check(const robot::Robot& robot, const std::vector<Sample>& s) {
  CentralZmpCheck c;
  const double g = robot.gait.g, com_above_waist = robot.gait.z_c - robot.gait.waist_height;
  const std::size_t n = s.size();
  auto com = [&](std::size_t i) {
    return Eigen::Vector3d(s[i].state.com.x(), s[i].state.com.y(), s[i].state.waist_z + com_above_waist);
  };
  for (std::size_t i = 0; i < n; ++i) {
    // Neighbours; beyond the ends the robot stands still at the end sample, one step away.
    const std::size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < n ? i + 1 : i;
    const double hm = i > 0 ? s[i].t - s[lo].t : (n > 1 ? s[1].t - s[0].t : 1.0);
    const double hp = i + 1 < n ? s[hi].t - s[i].t : (n > 1 ? s[n - 1].t - s[n - 2].t : 1.0);
    const Eigen::Vector3d x = com(i);
    // The three-point second difference on a (possibly uneven) grid: exact for quadratics.
    const Eigen::Vector3d acc = 2 * ((com(hi) - x) / hp - (x - com(lo)) / hm) / (hp + hm);
    // The ZMP of a point mass at height z: x - z x'' / (z'' + g).
    const Eigen::Vector2d zmp = x.head<2>() - x.z() * acc.head<2>() / (acc.z() + g);
    const double e = (s[i].state.zmp - zmp).norm();
    if (e > c.max_error) c.max_error = e, c.at = s[i].t;
    ++c.samples;
  }
  return c;
}

SlideCheck slide_check(const robot::Robot& robot, const std::vector<Sample>& s, double max_step) {
  SlideCheck c;
  c.min_height_moving = robot.gait.swing_heights.back() * 10;
  const double radius = std::hypot(robot.legs.foot_length, robot.legs.foot_width) / 2;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector4d& a = s[i].state.foot[f];
      const Eigen::Vector4d& b = s[i + 1].state.foot[f];
      // The farthest point of the sole moves by at most this much.
      const double motion = (b.head<2>() - a.head<2>()).norm() + radius * std::abs(b[3] - a[3]);
      const double low = std::min(a[2], b[2]);
      if (motion > max_step) c.min_height_moving = std::min(c.min_height_moving, low);
      if (low >= robot.gait.h_clear) continue;
      if (motion > c.max_low_motion) c.max_low_motion = motion, c.at = s[i].t;
      if (motion > max_step) ++c.violations;
    }
  }
  return c;
}

LandingCheck landing_check(const std::vector<Sample>& s, robot::Side first_support,
                           const std::vector<Eigen::Vector3d>& steps) {
  LandingCheck c;
  // The composed placements of each foot, in order: frame * step.
  std::array<std::vector<Eigen::Vector3d>, 2> expected;
  Eigen::Vector3d support(0, 0, 0);
  int foot = static_cast<int>(first_support);
  expected[foot].push_back(support);
  for (const Eigen::Vector3d& step : steps) {
    const Eigen::Vector2d p = support.head<2>() + Eigen::Rotation2Dd(support.z()) * step.head<2>();
    support = {p.x(), p.y(), support.z() + step.z()};
    foot = 1 - foot;
    expected[foot].push_back(support);
  }
  for (int f = 0; f < 2; ++f) {
    c.expected += expected[f].size();
    std::size_t contact = 0;
    bool on_ground = false;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    for (const Sample& x : s) {
      const Eigen::Vector4d& q = x.state.foot[f];
      const bool down = std::abs(q[2]) <= 1e-12;
      const Eigen::Vector3d here(q[0], q[1], q[3]);
      if (down && !on_ground) {
        first = here;
        if (contact < expected[f].size()) {
          c.max_position_error = std::max(c.max_position_error, (here.head<2>() - expected[f][contact].head<2>()).norm());
          c.max_yaw_error = std::max(c.max_yaw_error, std::abs(here.z() - expected[f][contact].z()));
        }
        ++contact;
      }
      if (down) c.max_ground_motion = std::max(c.max_ground_motion, (here - first).cwiseAbs().maxCoeff());
      on_ground = down;
    }
    c.found += contact;
  }
  return c;
}

}  // namespace footlab::planners::wpg
