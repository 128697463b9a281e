#include "planners/wpg/motion_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/wpg/support_polygon.hpp"

namespace footlab::planners::wpg {

MotionReport check_motion(const robot::Robot& robot, const robot::SelfCollision& collision,
                          const std::vector<Sample>& samples, Side first_support, const std::vector<Placement>& steps) {
  MotionReport r;
  r.zmp = central_zmp_check(robot, samples);
  r.slide = slide_check(robot, samples);
  std::vector<Eigen::Vector3d> composed;
  for (const Placement& p : steps) composed.emplace_back(p.x, p.y, p.yaw);
  r.landing = landing_check(samples, first_support, composed);
  r.kinematics = kinematic_summary(robot, collision, samples, false);
  r.min_support_margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const State& s = samples[i].state;
    const double m = zmp_support_margin(robot, s);
    if (m < r.min_support_margin) r.min_support_margin = m, r.min_support_margin_at = samples[i].t;
    if (i == 0) continue;
    const State& q = samples[i - 1].state;
    const double h = samples[i].t - samples[i - 1].t;
    for (int f = 0; f < 2; ++f)
      r.max_foot_speed = std::max(r.max_foot_speed, (s.foot[f].head<3>() - q.foot[f].head<3>()).norm() / h);
    const Eigen::Vector2d jump = s.com_velocity - q.com_velocity - 0.5 * h * (s.com_acceleration + q.com_acceleration);
    r.max_com_velocity_jump = std::max(r.max_com_velocity_jump, jump.norm());
  }
  if (!samples.empty())
    r.end_com_speed = std::max(samples.front().state.com_velocity.norm(), samples.back().state.com_velocity.norm());
  return r;
}

support::Json MotionReport::to_json(const robot::Robot& robot) const {
  return {{"passes", passes(robot)},
          {"central_zmp", {{"max_error_m", zmp.max_error}, {"at_s", zmp.at}, {"tolerance_m", 2e-4}, {"ok", zmp_ok()}}},
          {"support_polygon",
           {{"min_margin_m", min_support_margin}, {"at_s", min_support_margin_at}, {"required_m", robot.gait.zmp_margin},
            {"ok", support_ok(robot)}}},
          {"slide",
           {{"violations", slide.violations}, {"max_low_motion_m", slide.max_low_motion},
            {"min_height_moving_m", slide.min_height_moving}}},
          {"landing",
           {{"expected", landing.expected}, {"found", landing.found}, {"max_position_error_m", landing.max_position_error},
            {"max_yaw_error_rad", landing.max_yaw_error}, {"max_ground_motion_m", landing.max_ground_motion},
            {"ok", landing.ok()}}},
          {"kinematics",
           {{"reachable", kinematics.reachable}, {"min_joint_margin_rad", kinematics.min_joint_margin},
            {"min_self_distance_m", kinematics.min_self_distance}, {"ok", kinematics.feasible()}}},
          {"max_foot_speed_mps", max_foot_speed},
          {"max_swing_speed_bound_mps", robot.gait.max_swing_speed},
          {"max_com_velocity_jump_mps", max_com_velocity_jump},
          {"end_com_speed_mps", end_com_speed}};
}

}  // namespace footlab::planners::wpg
