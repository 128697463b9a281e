#pragma once
// The phases of a footlab walk (a STEPS.json, the steps of a plan) for the execution generator
// (execution.hpp). It starts and ends as wpg::make_walk does: in the via-point posture on the
// first support foot at the world origin (the other foot raised at (0, ±via_y, SF_z) in its
// frame, §4.2.1), and in the via-point posture on the last support foot. In between, each step
// is a single support (the swing foot comes down on its placement; the ZMP reference on the
// support sole's centre) then a double support (the ZMP reference shifts to the landed sole's
// centre). Unlike the half-steps, the CoM does not stop above the support foot: the preview
// controller moves it through every phase (a sequence-level CoM).
#include "planners/preview/footstep_plan.hpp"
#include "planners/wpg/trajectory_io.hpp"

namespace footlab::planners::preview {

// docs/wpg.md "Speed" says why these values.
// A swing lasts longer than given when its foot would otherwise move faster than the gait's
// max_swing_speed (execution_timeline.cpp).
struct ExecutionTiming {
  double single_support = 1.0;  // s: a swing from lift-off to landing, at least
  double double_support = 0.2;  // s: the ZMP shift from one sole's centre to the other's
  double first_descent = 0.6;   // s: the first swing, from the via-point posture down to its placement, at least
  double final_rise = 0.6;      // s: the last swing, from lift-off up to the via-point posture, at least
  double settle = 0.6;          // s: standing in the via-point posture until the CoM is at rest
  double rise = 0.2;            // s: the swing foot's rise from the floor to its height (and descent)
};

// The phases, 2 n + 2 of them for n steps (per step a single then a double support, then the
// final rise and the settle), phase i lengthened by extra[i] s where given;
// phase.swing_height is the swing's via-point height (steps.swing_heights, or the gait's via_z),
// swing_from_z / swing_to_z 0 on the floor and the swing height in the air.
Timeline execution_timeline(const robot::Robot& robot, const wpg::StepsFile& steps, const ExecutionTiming& timing,
                            const std::vector<double>& extra = {});

// The via-point height of swing k (k = n: the final rise) of a walk of n steps.
double swing_height(const robot::Robot& robot, const wpg::StepsFile& steps, std::size_t k);
// The swing foot's via-point placement (§4.2.1: (0, +-via_y) in the frame of the support foot
// `support`, with its orientation), in the world.
Placement via_point(const robot::Robot& robot, Side support, const Placement& support_pose);

// The step whose swing or ZMP shift contains t in a timeline of execution_timeline (n: the final
// rise and the settle).
std::size_t step_at(const Timeline& timeline, double t);
}  // namespace footlab::planners::preview
