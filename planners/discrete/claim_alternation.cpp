// Claim ch5-alternation (§5.2, Fig. 5.4): alternating left- and right-support nearest
// neighbours grows the tree towards regions that the global nearest neighbour reaches only after
// many samples. Measured: iterations and time to a solution, alternating vs global.
#include "planners/discrete/claim_common.hpp"
#include "planners/discrete/planning_claims.hpp"

namespace footlab::planners::discrete {

namespace {

support::ClaimResult run(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const auto volumes = claim_volumes(ctx);
  const std::size_t seeds = ctx.quick() ? 20 : 100;
  // Iterations to the first goal-reaching state (the stop rule disabled), within a budget.
  Termination budget;
  budget.max_iterations = ctx.quick() ? 20000 : 200000;
  budget.time_limit_s = 60.0;
  budget.thread_cpu_clock = true;  // the load and the thread count do not change what a trial can do
  PlannerSettings first_solution;
  first_solution.path_factor = 1e9;
  first_solution.shorten = false;  // the tree's growth alone
  support::ClaimResult r;
  support::CsvTable table = runs_table();
  TrialSummary s[2][2];  // [setup][alternate, global]
  for (int which = 1; which <= 2; ++which) {
    const SimpleSetup setup(robot, reconstructed_setup(which), model_of(*volumes), LowerLegModel::approximate(volumes),
                            kSetupPointSpacing, ctx.jobs);
    const std::string name = "setup" + std::to_string(which);
    for (int k = 0; k < 2; ++k) {
      const std::string planner = k == 0 ? "rrt" : "rrt-global";
      const auto runs = run_trials(ctx, setup, planner, seeds, budget, name + " " + planner, first_solution);
      s[which - 1][k] = summarise(runs);
      add_runs(table, name, runs);
      r.measured[name][planner] = {{"success_rate", s[which - 1][k].success_rate()},
                                   {"median_iterations", s[which - 1][k].median_iterations},
                                   {"median_time_s", s[which - 1][k].median_time_s},
                                   {"mean_steps", s[which - 1][k].mean_steps}};
      r.comparisons.push_back({name + " " + planner + ": median iterations, time, success",
                               k == 0 ? "fewer (Fig. 5.4 right)" : "more (Fig. 5.4 left)",
                               support::format_measured(s[which - 1][k].median_iterations) + ", " + support::format_measured(s[which - 1][k].median_time_s) +
                                   " s, " + support::format_measured(100 * s[which - 1][k].success_rate()) + " %"});
    }
  }
  table.write(ctx.artifact("runs.csv"));
  r.artifacts = {"runs.csv"};
  r.measured["seeds"] = seeds;
  r.measured["iteration_budget"] = *budget.max_iterations;
  bool better = true;
  for (int w = 0; w < 2; ++w)
    better = better && s[w][0].median_iterations < s[w][1].median_iterations && s[w][0].successes >= s[w][1].successes;
  r.ours = "median iterations alternating/global: Setup 1 " + support::format_measured(s[0][0].median_iterations) + "/" +
           support::format_measured(s[0][1].median_iterations) + ", Setup 2 " + support::format_measured(s[1][0].median_iterations) + "/" +
           support::format_measured(s[1][1].median_iterations);
  r.details = "Unfinished runs count with the iterations of their whole budget, so the medians are those of the "
              "iterations to a solution or to the end of the budget.";
  r.verdict = better ? support::Verdict::reproduced : support::Verdict::deviates;
  if (!better) r.reason = "the alternation did not need fewer iterations (or succeeded less often) on some setup";
  return r;
}

}  // namespace

support::Claim alternation_claim() {
  return {"ch5-alternation", "§5.2, Fig. 5.4", "alternating vs global nearest neighbours in the RRT variant",
          "alternating left/right nearest neighbours expands the tree more easily than the global nearest neighbour", run};
}

}  // namespace footlab::planners::discrete
