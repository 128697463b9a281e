#pragma once
// Footsteps -> the phases of a walk for the preview-control generator: the ZMP reference
// (held at the support foot's centre in single support, shifted linearly between the feet in
// double support), the swing foot (lifts, moves while in the air, lands) and the waist yaw
// (from the support foot's to the landing foot's, during single support).
#include <vector>

#include <Eigen/Core>

#include "planners/wpg/half_step.hpp"

namespace footlab::planners::preview {

using wpg::Placement;
using robot::Side;

struct Timing {
  double single_support = 0.7;  // s. assumed (Kajita et al. 2003 walk at 0.8 s per step)
  double double_support = 0.1;  // s. assumed
  double initial_hold = 0.8;    // s standing in double support before the first shift. assumed
  double final_hold = 1.6;      // s after the last shift, so that the CoM comes to rest. assumed
  double step_height = 0.05;    // m: apex of the swing foot. assumed
  double lift_fraction = 0.25;  // share of single support at each end where the foot moves only vertically
};

// World placements of the feet at the start (both on the ground, the CoM at rest between
// them) and steps, each the landing placement of the swing foot in the current support foot's
// frame, the feet alternating.
struct FootstepPlan {
  Side first_support = Side::left;
  Placement support_start, swing_start;
  std::vector<Placement> steps;
};
// The start of a STEPS.json walk: the first support foot at the origin, the other foot on the
// ground at the via-point's lateral offset (the half-step walk starts raised there).
FootstepPlan plan_from_steps(const robot::Robot& robot, Side first_support, const std::vector<Placement>& steps);

struct Phase {
  double begin = 0, end = 0;
  bool single_support = false;
  Side support = Side::left;
  Placement support_pose, swing_from, swing_to;  // world; swing_from == swing_to in double support
  Eigen::Vector2d zmp_from = Eigen::Vector2d::Zero(), zmp_to = Eigen::Vector2d::Zero();
  double waist_from = 0, waist_to = 0;
  // The execution generator (execution.hpp): the swing foot's height at the phase's ends (0: on
  // the ground; the swing height: in the via-point posture), its via-point height SF_z(T) and the
  // time it takes to rise to it from the floor (or come down). Unused by make_timeline's phases,
  // whose swing rises to Timing::step_height.
  double swing_from_z = 0, swing_to_z = 0, swing_height = 0, swing_rise = 0;
};

struct Timeline {
  std::vector<Phase> phases;
  double duration() const { return phases.back().end; }
  const Phase& at(double t) const;  // the phase containing t (the last one beyond the end)
  Eigen::Vector2d zmp_reference(double t) const;
};

Timeline make_timeline(const FootstepPlan& plan, const Timing& timing);

}  // namespace footlab::planners::preview
