#pragma once
// Every check of a sampled walk in one report, whatever generated it (the half-step sequence or
// the preview execution): (a) the central-difference ZMP in the general form, (b) no sliding,
// (c) the landings (motion_checks.hpp); the ZMP at least gait.zmp_margin inside the support
// polygon at every sample (support_polygon.hpp); IK reachable, within the joint limits and free
// of self-collision (kinematic_summary); and the swing feet's and the CoM's speeds.
#include <vector>

#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/motion_checks.hpp"
#include "support/json.hpp"

namespace footlab::planners::wpg {

struct MotionReport {
  CentralZmpCheck zmp;
  double min_support_margin = 0, min_support_margin_at = 0;  // m, s
  SlideCheck slide;
  LandingCheck landing;
  KinematicSummary kinematics;
  double max_foot_speed = 0;          // m/s: the fastest a foot moves between two samples (sole centre)
  double max_com_velocity_jump = 0;   // m/s: max |c'(t_i+1) - c'(t_i) - (c''(t_i) + c''(t_i+1)) h/2|
  double end_com_speed = 0;           // m/s: the CoM's speed at the first and last sample (at rest: 0)

  // Tolerances of docs/wpg.md: 2e-4 m for (a), the gait's ZMP margin, none for (b) and (c), the
  // joint limits and self-collision as in kinematic_check, the gait's max_swing_speed, and a CoM
  // at rest at both ends within 1e-5 m/s.
  bool zmp_ok() const { return zmp.max_error <= 2e-4; }
  bool support_ok(const robot::Robot& robot) const { return min_support_margin >= robot.gait.zmp_margin; }
  bool speed_ok(const robot::Robot& robot) const { return max_foot_speed <= robot.gait.max_swing_speed; }
  bool at_rest() const { return end_com_speed <= 1e-5; }
  bool passes(const robot::Robot& robot) const {
    return zmp_ok() && support_ok(robot) && slide.violations == 0 && landing.ok() && kinematics.feasible() &&
           speed_ok(robot) && at_rest();
  }
  support::Json to_json(const robot::Robot& robot) const;
};

// `steps` as given to make_walk (each in the frame of the current support foot).
MotionReport check_motion(const robot::Robot& robot, const robot::SelfCollision& collision,
                          const std::vector<Sample>& samples, Side first_support, const std::vector<Placement>& steps);

}  // namespace footlab::planners::wpg
