// Claim ch5-rrt-vs-astar (§5.3.1, Fig. 5.5): on Setup 1 (few local minima) RRT and A* take
// similar times and A* finds fewer steps; on Setup 2 (a strong local minimum) A* fails within
// the budget while RRT always succeeds (29.8 s on average on the thesis's machine).
#include <cmath>

#include "planners/discrete/claim_common.hpp"
#include "planners/discrete/planning_claims.hpp"
#include "planners/scene/render.hpp"
#include "support/text.hpp"

namespace footlab::planners::discrete {

namespace {

support::ClaimResult run(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  double build_s = 0;
  const auto volumes = claim_volumes(ctx, &build_s);
  const std::size_t seeds = ctx.quick() ? 6 : 30;
  Termination rrt_budget, astar_budget;
  rrt_budget.time_limit_s = ctx.quick() ? 5.0 : 60.0;
  astar_budget.time_limit_s = ctx.quick() ? 10.0 : 60.0;
  // Budgets and times in the solving thread's CPU time: whether A* finishes Setup 2 within its
  // budget, and the Setup 1 ratio, do not depend on the machine's load.
  rrt_budget.thread_cpu_clock = astar_budget.thread_cpu_clock = true;

  support::ClaimResult r;
  support::CsvTable table = runs_table();
  TrialSummary rrt[2];
  SolveResult astar[2];
  for (int which = 1; which <= 2; ++which) {
    const scene::Scene& scene = reconstructed_setup(which);
    const SimpleSetup setup(robot, scene, model_of(*volumes), LowerLegModel::approximate(volumes), kSetupPointSpacing,
                            ctx.jobs);
    const std::string name = "setup" + std::to_string(which);
    const auto runs = run_trials(ctx, setup, "rrt", seeds, rrt_budget, name + " rrt");
    astar[which - 1] = setup.solve("astar", ctx.seed, astar_budget);
    rrt[which - 1] = summarise(runs);
    add_runs(table, name, runs);
    add_runs(table, name, {astar[which - 1]});
    for (const SolveResult& run : {runs.front(), astar[which - 1]}) {
      const std::string file = name + "-" + run.plan.planner + ".svg";
      scene::render_scene(ctx.artifact(file), scene, robot, &run.plan);
      r.artifacts.push_back(file);
    }
    r.measured[name] = {{"obstacle_points", setup.points().size()},
                        {"rrt", {{"trials", seeds}, {"success_rate", rrt[which - 1].success_rate()},
                                 {"mean_time_s", rrt[which - 1].mean_time_s}, {"median_time_s", rrt[which - 1].median_time_s},
                                 {"mean_steps", rrt[which - 1].mean_steps}, {"mean_checks", rrt[which - 1].mean_checks}}},
                        {"astar", {{"found", astar[which - 1].plan.found}, {"status", to_string(astar[which - 1].status)},
                                   {"time_s", astar[which - 1].plan.time_s}, {"steps", astar[which - 1].plan.steps.size()},
                                   {"checks", astar[which - 1].plan.collision_checks},
                                   {"states", astar[which - 1].plan.tree_nodes}}}};
  }
  table.write(ctx.artifact("runs.csv"));
  r.artifacts.push_back("runs.csv");
  r.measured["budgets_s"] = {{"rrt", *rrt_budget.time_limit_s}, {"astar", *astar_budget.time_limit_s}};
  r.measured["swept_volume_build_s"] = build_s;

  // Setup 1: "approximately the same" time, A* fewer steps. We call times similar within a
  // factor of 10 of each other (the thesis gives no number).
  const SolveResult& a1 = astar[0];
  const double ratio = a1.plan.found && rrt[0].median_time_s > 0 ? a1.plan.time_s / rrt[0].median_time_s : 0;
  const bool similar = a1.plan.found && ratio <= 10 && ratio >= 0.1;
  const bool fewer = a1.plan.found && rrt[0].successes > 0 && a1.plan.steps.size() <= rrt[0].mean_steps;
  const bool astar_fails = !astar[1].plan.found;
  const bool rrt_always = rrt[1].successes == rrt[1].trials;
  r.comparisons = {
      {"Setup 1: A* time / RRT median time", "about 1", a1.plan.found ? support::format_measured(ratio) : "A* not found"},
      {"Setup 1: steps A* vs RRT mean", "A* fewer", std::to_string(a1.plan.steps.size()) + " vs " + support::format_measured(rrt[0].mean_steps)},
      {"Setup 2: A* within the budget", "fails", astar_fails ? "fails (" + support::format_measured(*astar_budget.time_limit_s) + " s)" : "found"},
      {"Setup 2: RRT success", "always", std::to_string(rrt[1].successes) + "/" + std::to_string(rrt[1].trials)},
      {"Setup 2: RRT mean time", "29.8 s (Xeon 2.0 GHz, swept volumes)", support::format_measured(rrt[1].mean_time_s) + " s"},
      {"Setup 2: RRT mean steps", "-", support::format_measured(rrt[1].mean_steps)}};
  r.ours = "Setup 1: A*/RRT time " + support::format_measured(ratio) + ", steps " + std::to_string(a1.plan.steps.size()) + " vs " +
           support::format_measured(rrt[0].mean_steps) + "; Setup 2: A* " + (astar_fails ? "fails" : "finds") + ", RRT " +
           std::to_string(rrt[1].successes) + "/" + std::to_string(rrt[1].trials) + " in " + support::format_measured(rrt[1].mean_time_s) +
           " s mean";
  r.details = "Reconstructed setups (examples/, docs/discrete.md), obstacle points every " + support::format_measured(kSetupPointSpacing) +
              " m, lower legs by the swept-volume approximation (" + (ctx.quick() ? "coarse build" : "full build") +
              "), " + std::to_string(seeds) + " RRT seeds per setup, A* deterministic.";
  if (similar && fewer && astar_fails && rrt_always) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = std::string(similar ? "" : "Setup 1 times not within a factor 10; ") + (fewer ? "" : "A* not fewer steps on Setup 1; ") +
               (astar_fails ? "" : "A* solved Setup 2 within the budget; ") + (rrt_always ? "" : "RRT failed some Setup 2 runs");
  }
  return r;
}

}  // namespace

support::Claim rrt_vs_astar_claim() {
  return {"ch5-rrt-vs-astar", "§5.3.1, Fig. 5.5",
          "RRT variant vs A* on Setups 1 and 2",
          "Setup 1: similar times, A* fewer steps; Setup 2: A* fails, RRT always succeeds (29.8 s on average)", run};
}

}  // namespace footlab::planners::discrete
