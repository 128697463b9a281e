#include "planners/feasibility/isolated_step.hpp"

namespace footlab::planners::feasibility {

preview::PreviewParameters isolated_step_parameters() {
  preview::PreviewParameters p;
  p.timing.initial_hold = 0.4;
  p.timing.final_hold = 1.0;
  return p;
}

StepEvaluator::StepEvaluator(const robot::Robot& robot, wpg::Margins margins, preview::PreviewParameters parameters)
    : robot_(robot), margins_(margins), generator_(robot, parameters), collision_(robot) {}

preview::FootstepPlan StepEvaluator::plan(const StepGeometry& step) const {
  preview::FootstepPlan p;
  p.first_support = robot::Side::right;  // Fig. 3.5: the right foot is the stable one
  p.support_start = {0, 0, 0};
  p.swing_start = step.from;
  p.steps = {step.to};
  return p;
}

wpg::Feasibility StepEvaluator::evaluate(const StepGeometry& step) const {
  const preview::PreviewWalk w = walk(step);
  return wpg::evaluate_feasibility(robot_, collision_, preview::with_reference_zmp(w), margins_);
}

}  // namespace footlab::planners::feasibility
