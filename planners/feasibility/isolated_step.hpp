#pragma once
// Isolated steps (§3.4.1): the stable (right) foot at the origin, the swing (left) foot from
// (x_i, y_i, theta_i) to (x_f, y_f, theta_f); the CoM at rest at the middle of the feet at the
// start and the end, at the fixed height z_c; the waist yaw from the stable foot's to the final
// swing foot's. The trajectory is the preview-control generator's (planners/preview) for that
// one step, hence unique for the 6 parameters, and its feasibility is f_sigma of §3.1
// (wpg::evaluate_feasibility: self-collision, joint limits, deviation and variance of the
// multibody ZMP from the reference).
#include "planners/preview/generator.hpp"
#include "planners/wpg/feasibility.hpp"

namespace footlab::planners::feasibility {

using preview::Placement;

struct StepGeometry {
  Placement from, to;  // the swing foot, in the stable foot's frame (yaw in radians)
};

// Timing of an isolated step: shorter holds than a walk's (the CoM comes to rest in the final
// hold; the initial hold leaves room for the preview's anticipation).
preview::PreviewParameters isolated_step_parameters();

class StepEvaluator {
 public:
  explicit StepEvaluator(const robot::Robot& robot, wpg::Margins margins = {},
                         preview::PreviewParameters parameters = isolated_step_parameters());
  const robot::Robot& robot() const { return robot_; }
  const wpg::Margins& margins() const { return margins_; }
  const preview::PreviewGenerator& generator() const { return generator_; }

  preview::FootstepPlan plan(const StepGeometry& step) const;
  preview::PreviewWalk walk(const StepGeometry& step) const { return generator_.generate(plan(step)); }
  // f_sigma and its four terms; thread-safe.
  wpg::Feasibility evaluate(const StepGeometry& step) const;

 private:
  const robot::Robot& robot_;
  wpg::Margins margins_;
  preview::PreviewGenerator generator_;
  robot::SelfCollision collision_;
};

}  // namespace footlab::planners::feasibility
