#pragma once
// Checks of a sampled walk (the 5 ms output), each simpler than and independent of the
// generator: they read only the sampled CoM, ZMP and feet.
//  (a) the pendulum: the ZMP recomputed from the sampled CoM by central differences, in the
//      general form x - z x''/(z'' + g) of a CoM at height z = z_c + (waist_z - waist_height)
//      (the waist is lowered during long steps), equals the ZMP column at every sample,
//      junctions included; before
//      the first and after the last sample the robot stands still (the walk starts and ends
//      at rest), so the stencil is central there too;
//  (b) no sliding: between two samples, a foot below h_clear moves horizontally (its sole's
//      farthest point, turning included) by at most `max_step` (1 mm);
//  (c) the feet land where the steps compose, and stay there while on the ground.
#include <vector>

#include "planners/wpg/lipm.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::wpg {

struct CentralZmpCheck {
  double max_error = 0;  // max |ZMP - (x - z x''/(z'' + g))| (m)
  double at = 0;         // where (s)
  std::size_t samples = 0;
};
CentralZmpCheck central_zmp_check(const robot::Robot& robot, const std::vector<Sample>& samples);

struct SlideCheck {
  double max_low_motion = 0;  // largest per-sample horizontal motion of a foot below h_clear (m)
  double at = 0;
  std::size_t violations = 0;  // sample pairs with more than max_step
  double min_height_moving = 0;  // lowest height of a foot moving by more than max_step (m)
};
SlideCheck slide_check(const robot::Robot& robot, const std::vector<Sample>& samples, double max_step = 1e-3);

struct LandingCheck {
  std::size_t expected = 0, found = 0;  // ground contacts (both feet, the initial ones included)
  double max_position_error = 0, max_yaw_error = 0;  // between found and composed placements
  double max_ground_motion = 0;  // largest motion of a foot during one ground contact (m)
  bool ok(double tolerance = 1e-9) const {
    return expected == found && max_position_error <= tolerance && max_yaw_error <= tolerance &&
           max_ground_motion <= tolerance;
  }
};
// `steps` as given to make_walk: each in the frame of the current support foot, the first
// support foot at the world origin; the other foot starts in the air.
LandingCheck landing_check(const std::vector<Sample>& samples, robot::Side first_support,
                           const std::vector<Eigen::Vector3d>& steps);

}  // namespace footlab::planners::wpg
