#pragma once
// The walk of the steps a steering mechanism executed (steer.hpp) and the independent check of
// it: the isolated steps are read back from the walk's 5 ms samples (the footprints each foot
// leaves on the ground), not from the mechanism's bookkeeping, and each is evaluated again by
// the true f_sigma (§3.4.1, orientations included).
#include <vector>

#include "planners/feasibility/steer.hpp"
#include "planners/preview/generator.hpp"
#include "planners/wpg/trajectory_io.hpp"

namespace footlab::planners::feasibility {

// The executed steps as STEPS (the left foot swings first, Fig. 3.5) and their walk by the
// preview-control generator from the start of `wpg preview`.
wpg::StepsFile executed_steps(const SteerResult& result);
preview::PreviewWalk executed_walk(const robot::Robot& robot, const preview::PreviewGenerator& generator,
                                   const SteerResult& result);

struct WalkedStep {
  double t = 0;        // the first sample at which the swing foot has left its footprint
  bool left_swing = true;
  StepGeometry step;   // in the stance foot's frame, mirrored to a left swing foot
  wpg::Feasibility truth;
};

// A step: a foot lifts off its footprint (z > 0) and lands (z = 0) while the other stays on its
// own; a foot that moves on the ground, or both feet in the air, is an InternalError.
std::vector<WalkedStep> steps_as_walked(const std::vector<wpg::Sample>& samples);

struct WalkCheck {
  std::vector<WalkedStep> steps;
  std::size_t infeasible = 0;  // steps with f_sigma <= 0 (or unreachable)
  double min_f_sigma = 0;
  support::Json to_json() const;
};
WalkCheck check_walk(const StepEvaluator& evaluator, const std::vector<wpg::Sample>& samples, int jobs);

// max over the steps of the largest coordinate difference (m, rad) between the walked steps and
// the executed ones; +infinity when their numbers differ.
double largest_difference(const std::vector<WalkedStep>& walked, const std::vector<ExecutedStep>& executed);

}  // namespace footlab::planners::feasibility
