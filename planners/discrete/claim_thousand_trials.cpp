// Claim ch5-1000-trials (§5.4): the PQP variant (swept meshes against the obstacles with a BVH
// collision checker) on Setup 2: 1000 trials, always a solution, 1.60 s on average (Xeon
// 2.40 GHz), 28.5 steps, 18,000 collision checks.
#include "planners/discrete/claim_common.hpp"
#include "planners/discrete/planning_claims.hpp"
#include "planners/scene/render.hpp"

namespace footlab::planners::discrete {

namespace {

support::ClaimResult run(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const auto volumes = claim_volumes(ctx);
  const std::size_t trials = ctx.quick() ? 100 : 1000;
  Termination budget;
  budget.time_limit_s = ctx.quick() ? 5.0 : 30.0;
  // Thread CPU time: the trials run side by side on ctx.jobs threads, and neither their number
  // nor the machine's load changes what a trial can do within its budget.
  budget.thread_cpu_clock = true;
  const scene::Scene& scene = reconstructed_setup(2);
  const SimpleSetup setup(robot, scene, model_of(*volumes), LowerLegModel::mesh(volumes), kSetupPointSpacing, ctx.jobs);
  const auto runs = run_trials(ctx, setup, "rrt", trials, budget, "setup2 rrt mesh");
  const TrialSummary s = summarise(runs);

  support::ClaimResult r;
  support::CsvTable table = runs_table();
  add_runs(table, "setup2", runs);
  table.write(ctx.artifact("trials.csv"));
  scene::render_scene(ctx.artifact("setup2-rrt-mesh.svg"), scene, robot, &runs.front().plan);
  r.artifacts = {"trials.csv", "setup2-rrt-mesh.svg"};
  r.measured = {{"trials", trials},          {"success_rate", s.success_rate()}, {"mean_time_s", s.mean_time_s},
                {"median_time_s", s.median_time_s}, {"max_time_s", s.max_time_s}, {"mean_steps", s.mean_steps},
                {"median_steps", s.median_steps}, {"mean_collision_checks", s.mean_checks},
                {"median_collision_checks", s.median_checks}, {"mean_steps_first_plan", s.mean_steps_first},
                {"median_time_first_plan_s", s.median_time_first_s}, {"mean_checks_first_plan", s.mean_checks_first},
                {"median_checks_first_plan", s.median_checks_first}, {"exact_check_rejections", s.exact_rejections}, {"mean_turn_deg", s.mean_turn_deg},
                {"budget_s", *budget.time_limit_s}};
  const std::string medians = " (median " ;
  r.comparisons = {{"success rate", "100 % (1000 trials)", support::format_measured(100 * s.success_rate()) + " % (" + std::to_string(trials) + " trials)"},
                   {"mean time", "1.60 s (Xeon 2.40 GHz)", support::format_measured(s.mean_time_s) + " s" + medians + support::format_measured(s.median_time_s) + " s)"},
                   {"mean steps", "28.5", support::format_measured(s.mean_steps) + medians + support::format_measured(s.median_steps) + "; first plans " + support::format_measured(s.mean_steps_first) + ")"},
                   {"mean collision checks", "18,000", support::format_measured(s.mean_checks) + medians + support::format_measured(s.median_checks) + ")"},
                   {"the first plans: mean time, steps, checks", "-",
                    support::format_measured(s.mean_time_first_s) + " s, " + support::format_measured(s.mean_steps_first) + " steps, " +
                        support::format_measured(s.mean_checks_first) + " checks" + medians + support::format_measured(s.median_checks_first) + ")"},
                   {"steps the exact check refused", "-", std::to_string(s.exact_rejections)},
                   {"the feet's turn per plan (sum of |theta|, straightened)", "-", support::format_measured(s.mean_turn_deg) + " deg"}};
  r.ours = support::format_measured(100 * s.success_rate()) + " % success, " + support::format_measured(s.mean_time_s) + " s, " + support::format_measured(s.mean_steps) +
           " steps, " + support::format_measured(s.mean_checks) + " checks on average (first plans: " +
           support::format_measured(s.mean_steps_first) + " steps after " + support::format_measured(s.mean_checks_first) + " checks)";
  r.details = "Setup 2 reconstructed (docs/discrete.md), so steps and checks depend on our scene and model. The RRT stops "
              "growing at its first plan checked exactly and shortens it in the rest of its budget (rrt.hpp); the verdict "
              "compares the success rate and the mean time, steps and checks of the plans returned (shortened: the "
              "shortening's time and checks included) with the thesis's (§5.4: its RRT did not shorten; \"18,000 collision "
              "checks were needed before finding a solution\"). The first plans, before the shortening, are shown beside.";
  const bool all = s.successes == s.trials, fast = s.mean_time_s <= 1.60, short_plans = s.mean_steps <= 28.5,
             few_checks = s.mean_checks <= 18000;
  if (all && fast && short_plans && few_checks) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = std::string(all ? "" : "some trials found no plan within the budget; ") + (fast ? "" : "mean time above 1.60 s; ") +
               (short_plans ? "" : "mean steps above 28.5; ") + (few_checks ? "" : "mean checks above 18,000");
  }
  return r;
}

}  // namespace

support::Claim thousand_trials_claim() {
  return {"ch5-1000-trials", "§5.4", "1000 RRT trials on Setup 2 with swept meshes (PQP variant)",
          "always a solution; 1.60 s, 28.5 steps and 18,000 collision checks on average", run};
}

}  // namespace footlab::planners::discrete
