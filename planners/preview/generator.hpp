#pragma once
// The preview-control walking pattern generator (Kajita et al. 2003): the ZMP reference of the
// footsteps tracked by the cart-table preview controller on each horizontal axis at the robot's
// z_c, the swing foot and waist yaw of the timeline, and the joint angles by the analytic IK
// of the half-step generator (wpg::solve_ik). The samples are wpg::Samples, so f_sigma
// (wpg::evaluate_feasibility) and the trajectory CSV apply unchanged.
#include <vector>

#include "planners/preview/cart_table.hpp"
#include "planners/preview/footstep_plan.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::preview {

struct PreviewParameters {
  Timing timing;
  ControllerWeights weights;
  double dt = 0.005;  // s: the controller's period and the sampling step (5 ms)
};

struct PreviewWalk {
  Timeline timeline;
  // state.zmp is the cart-table ZMP p = c - (z_c/g) c''; zmp_reference the tracked reference.
  std::vector<wpg::Sample> samples;
  std::vector<Eigen::Vector2d> zmp_reference;
  bool all_reachable = true;
};

class PreviewGenerator {
 public:
  PreviewGenerator(const robot::Robot& robot, PreviewParameters parameters = {});
  const PreviewController& controller() const { return controller_; }
  const PreviewParameters& parameters() const { return parameters_; }
  // with_ik false: the joint angles are left at 0 (the pendulum and feet only).
  PreviewWalk generate(const FootstepPlan& plan, bool with_ik = true) const;

 private:
  const robot::Robot& robot_;
  PreviewParameters parameters_;
  PreviewController controller_;
};

// The samples with state.zmp replaced by the reference: the ZMP that the multibody ZMP is
// compared with in f_sigma (§3.1: "verify that it stays close to the ZMP reference").
std::vector<wpg::Sample> with_reference_zmp(const PreviewWalk& walk);

}  // namespace footlab::planners::preview
