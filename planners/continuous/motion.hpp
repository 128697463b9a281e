#pragma once
// The walking motion of a footprint sequence (§6.7.1, §6.7.3): the raw ∩-shaped steps built by
// the half-step generator in the world frame, their checks (soles on free lower boxes, each leg
// below h_m inside its lower boxes, f_σ >= 0 per transition), and the smoothing of one overlap
// under the real bodies against the scene's boxes (FCL, planners/scene).
#include <vector>

#include "planners/continuous/steps.hpp"
#include "planners/robot/body.hpp"
#include "planners/scene/box_collision.hpp"
#include "planners/wpg/sampling.hpp"
#include "planners/wpg/smoothing.hpp"

namespace footlab::planners::continuous {

// Transition k (downward half-step landing footprints[k+1], upward half-step lifting
// footprints[k]) for k = 0 .. n-2, in the world frame, the waist lowered as wpg::make_walk lowers
// it; the walk starts in the via-point posture on footprints[0] (ENV.json's start).
std::vector<wpg::HalfStep> transition_half_steps(const robot::Robot& robot, const Footprint& support,
                                                 const Footprint& landing);
wpg::Sequence raw_walk(const robot::Robot& robot, const std::vector<Footprint>& footprints);

// One transition of the raw walk (support, then landing): f_σ (eq. 3.3) on its samples, and how far
// a point of a leg's bodies below h_m leaves the lower box (no margin) of the placement its foot
// stands on, leaves or reaches (0: never); with `boxes`, whether a body meets a box of the scene.
struct RawTransitionCheck {
  double f_sigma = 0, outside_lower_box = 0;
  bool meets_box = false;
  bool passes() const { return f_sigma >= 0 && outside_lower_box <= 0 && !meets_box; }
};
RawTransitionCheck check_raw_transition(const robot::Robot& raw, const robot::SelfCollision& self, const ContinuousModel& model,
                                        const Footprint& support, const Footprint& landing,
                                        const scene::RobotBoxCollision* boxes = nullptr);

struct RawStepCheck {
  std::size_t transitions = 0;
  double worst_f_sigma = 1e9;
  std::size_t worst_transition = 0;
  double worst_outside_lower_box = 0;  // m, of a leg point below h_m outside its lower boxes (0: none)
  std::string failure;                 // empty when every transition passes
};
// Every transition of the raw walk: f_σ (eq. 3.3) >= 0 on its samples; every point of a leg's
// bodies below h_m inside the lower box (no margin) of the placement the foot stands on, leaves
// or reaches; the soles' lower boxes free at the construction margin.
RawStepCheck check_raw_walk(const robot::Robot& raw, const Validity& construction, const std::vector<Footprint>& footprints);

inline constexpr double kSwingClearance = 0.05;  // m: a foot moving horizontally is this high at least
// The real bodies against the scene's boxes, the joint limits / self-collision, and no foot
// sliding (moving horizontally below kSwingClearance) on a window.
wpg::TrajectoryCheck body_check(const robot::Robot& robot, const robot::SelfCollision& self,
                                const scene::RobotBoxCollision& boxes);

// Smooths overlap k of `seq` (§4.2.2): the largest acceptable under `check` below its bound.
wpg::OverlapSearch smooth_overlap(const robot::Robot& robot, wpg::Sequence& seq, std::size_t k,
                                  const wpg::TrajectoryCheck& check, int max_evaluations = 12);

}  // namespace footlab::planners::continuous
