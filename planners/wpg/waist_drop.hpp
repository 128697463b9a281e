#pragma once
// How far a transition lowers the waist (§6.7.3: "small variations of the CoM height during the
// steps compensate for this effect"). At rest, a foot lands while the CoM stands above the other
// foot (the end of a downward swing) and lifts off while it stands above the landed one (the
// start of an upward swing): there one leg reaches furthest. The waist comes down just enough
// for that leg's knee to stay bent by at least gait.knee_min_deg, and at most by
// gait.max_waist_drop; a step that needs no drop gets none.
#include "planners/robot/robot_model.hpp"
#include "planners/wpg/half_step.hpp"

namespace footlab::planners::wpg {

// The highest waist from which a leg whose hip is at (hip_x, hip_y) horizontally reaches a flat
// foot at (foot_x, foot_y) with its knee bent by knee_min_deg (+infinity when the knee bends
// that much at any height: the hip is within the leg's length of the ankle; -infinity when the
// foot is out of reach horizontally).
double highest_waist(const robot::Robot& robot, double hip_x, double hip_y, double foot_x, double foot_y);

// The drop of transition <Q_support, step, Q_other> with the support foot on the left (the right
// foot lands at `step` in the left foot's frame; the mirrored step for a right support gives the
// same drop).
double waist_drop(const robot::Robot& robot, const Placement& step);

}  // namespace footlab::planners::wpg
