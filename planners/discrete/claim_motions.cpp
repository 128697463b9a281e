#include "planners/discrete/claim_motions.hpp"

namespace footlab::planners::discrete {

std::size_t smoothing_claim_plans(const support::ClaimContext& ctx) { return ctx.quick() ? 2 : 10; }

Termination smoothing_claim_budget(const support::ClaimContext& ctx) {
  Termination budget;
  budget.time_limit_s = ctx.quick() ? 5.0 : 30.0;
  budget.thread_cpu_clock = true;  // the load and the thread count do not change what a trial can do
  return budget;
}

SimpleSetup smoothing_claim_setup(const support::ClaimContext& ctx, const robot::Robot& robot, int which,
                                  const std::shared_ptr<const SweptVolumes>& volumes) {
  return SimpleSetup(robot, reconstructed_setup(which), model_of(*volumes), LowerLegModel::approximate(volumes),
                     kSetupPointSpacing, ctx.jobs);
}

const std::vector<SteppingScene>& stepping_over_scenes() {
  static const std::vector<SteppingScene> scenes = {
      {"bar 5 cm above the floor, 8 x 8 cm (Fig. 5.8 left)", "bar-5cm.json"},
      {"cable 10 cm above the floor, 1 cm (Fig. 5.8 right)", "cable-10cm.json"},
      {"bar 8 x 8 cm lying on the floor", "bar-floor-8cm.json"}};
  return scenes;
}

std::size_t stepping_over_trials(const support::ClaimContext& ctx) { return ctx.quick() ? 2 : 10; }

Termination stepping_over_budget(const support::ClaimContext& ctx) {
  Termination budget;
  budget.time_limit_s = ctx.quick() ? 20.0 : 60.0;
  return budget;
}

PlanMotions plan_motions(const robot::Robot& robot, const scene::Scene& scene, const scene::Plan& plan,
                         const TransitionModel* lower) {
  PlanMotions m;
  m.plan = plan;
  if (lower) lower_swings(robot, scene, *lower, m.plan);
  m.raw = plan_walk(robot, m.plan);
  m.smoothed = m.raw;
  m.smoothing = smooth_plan(robot, scene, m.smoothed);
  return m;
}

}  // namespace footlab::planners::discrete
