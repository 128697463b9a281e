#include "planners/simulation/planning_motions.hpp"

#include <numbers>

#include "planners/continuous/online_claim_runs.hpp"
#include "planners/discrete/claim_motions.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::simulation {

namespace {

// At quick scale: the online claim's second goal (its first, a 134 s walk, would take the
// simulation 15 s); at full scale the first two plans of each stepping-over scene (each RRT run
// may take the claim's 60 s budget).
constexpr std::size_t kQuickOnlineGoal = 1;
constexpr std::size_t kSteppingOverRuns = 2;

// A walk started on the scene's start footprint (plan_walk) placed in the scene's frame.
robot::Pose start_frame(const scene::Scene& scene) {
  return robot::yaw_pose(scene.start.x, scene.start.y, 0, scene.start.theta_deg * std::numbers::pi / 180);
}

void add_plan_motions(std::vector<ScenarioMotion>& out, const support::ClaimContext& ctx, const char* claim,
                      const std::string& scene_label, const scene::Scene& scene, const discrete::SimpleSetup& setup,
                      std::size_t runs, const discrete::Termination& budget, const discrete::TransitionModel* lower) {
  const std::shared_ptr<const robot::Robot> robot = std::make_shared<const robot::Robot>(robot::default_robot());
  const auto results = discrete::run_trials(ctx, setup, "rrt", runs, budget, std::string("walk-in-simulation: ") + claim);
  for (const discrete::SolveResult& r : results) {
    if (!r.plan.found) continue;
    const discrete::PlanMotions m = discrete::plan_motions(*robot, scene, r.plan, lower);
    out.push_back({claim, scene_label + ", seed " + std::to_string(r.plan.seed), robot,
                   planned_motion(*robot, wpg::sample(*robot, m.smoothed, robot->gait.sample_dt), start_frame(scene)),
                   scene.boxes});
  }
}

}  // namespace

std::vector<ScenarioMotion> planning_claim_motions(const support::ClaimContext& ctx) {
  using namespace discrete;
  std::vector<ScenarioMotion> out;
  const robot::Robot& robot = robot::default_robot();
  {
    const auto volumes = claim_volumes(ctx);
    for (int which = ctx.quick() ? 2 : 1; which <= 2; ++which)
      add_plan_motions(out, ctx, "ch5-smoothing", "Setup " + std::to_string(which), reconstructed_setup(which),
                       smoothing_claim_setup(ctx, robot, which, volumes), ctx.quick() ? 1 : smoothing_claim_plans(ctx),
                       smoothing_claim_budget(ctx), nullptr);
  }
  if (!ctx.quick()) {
    const auto volumes = claim_volumes(ctx, nullptr, true);
    const TransitionModel model = model_of(*volumes);
    for (const SteppingScene& spec : stepping_over_scenes()) {
      const scene::Scene scene = scene::read_scene(scene::example_path(spec.file), robot);
      const SimpleSetup setup(robot, scene, model, LowerLegModel::approximate(volumes), kSteppingPointSpacing, ctx.jobs);
      add_plan_motions(out, ctx, "ch5-stepping-over", spec.label, scene, setup, kSteppingOverRuns,
                       stepping_over_budget(ctx), &model);
    }
  }
  {
    const std::unique_ptr<continuous::OnlineClaimSetup> setup = continuous::online_claim_setup(ctx);
    const std::shared_ptr<const robot::Robot> raw = std::make_shared<const robot::Robot>(setup->raw);
    // The goals are planned in order from the seeded OMPL, as the claim plans them.
    for (std::size_t g = 0; g < continuous::online_claim_goals(ctx); ++g) {
      if (ctx.quick() && g != kQuickOnlineGoal) {
        continuous::online_claim_path(*setup, g);  // the claim's draws, for the next goals' paths
        continue;
      }
      const auto on = continuous::online_claim_goal(*setup, g, continuous::online_claim_playback_speed(ctx));
      if (!on || !on->complete || on->motion.size() == 0) continue;
      // The online motion is in the room's frame already.
      out.push_back({"ch6-online", "room, goal " + std::to_string(g + 1), raw,
                     planned_motion(*raw, wpg::sample(*raw, on->motion, raw->gait.sample_dt)), setup->room.boxes});
    }
  }
  return out;
}

}  // namespace footlab::planners::simulation
