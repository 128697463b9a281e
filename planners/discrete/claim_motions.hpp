#pragma once
// The motions of the planning claims ch5-smoothing and ch5-stepping-over, built as they build
// them (the same scenes, RRT budgets, seeds and pipeline: plan, lower the swings, walk, smooth),
// for the claims themselves and for walk-in-simulation, which runs them in the rigid-body
// simulation (planners/simulation/claims.cpp).
#include <string>
#include <vector>

#include "planners/discrete/claim_common.hpp"
#include "planners/discrete/plan_motion.hpp"

namespace footlab::planners::discrete {

// ch5-smoothing: RRT plans on the reconstructed setups, each run's budget (thread CPU time).
std::size_t smoothing_claim_plans(const support::ClaimContext& ctx);
Termination smoothing_claim_budget(const support::ClaimContext& ctx);
SimpleSetup smoothing_claim_setup(const support::ClaimContext& ctx, const robot::Robot& robot, int which,
                                  const std::shared_ptr<const SweptVolumes>& volumes);

// ch5-stepping-over: the scenes (examples/), the point spacing of their obstacle points, the
// trials per scene and each one's budget (wall-clock time).
struct SteppingScene {
  const char* label;
  const char* file;
};
const std::vector<SteppingScene>& stepping_over_scenes();
inline constexpr double kSteppingPointSpacing = 0.02;
std::size_t stepping_over_trials(const support::ClaimContext& ctx);
Termination stepping_over_budget(const support::ClaimContext& ctx);

// A found plan's motions: its raw walk and the walk smoothed (§5.3.2), in the frame of the walk
// started on the scene's start (plan_walk); with `lower`, the swings lowered first (lower_swings,
// as ch5-stepping-over does), which needs the transition model.
struct PlanMotions {
  scene::Plan plan;  // the swings lowered when asked
  wpg::Sequence raw, smoothed;
  PlanSmoothing smoothing;
};
PlanMotions plan_motions(const robot::Robot& robot, const scene::Scene& scene, const scene::Plan& plan,
                         const TransitionModel* lower = nullptr);

}  // namespace footlab::planners::discrete
