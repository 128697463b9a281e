// Claim ch5-smoothing (§5.3.2): smoothing a raw plan with the homotopy of §4.2.2 (classical
// collision checks, no swept volumes) takes less time than executing the final motion, so that
// it can run while the robot walks: Setup 1 14.4 s vs 31.1 s, Setup 2 13.4 s vs 41.6 s (means
// over 10 plans each).
#include "planners/discrete/claim_common.hpp"
#include "planners/discrete/claim_motions.hpp"
#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/plan_view.hpp"
#include "planners/discrete/planning_claims.hpp"
#include "support/text.hpp"

namespace footlab::planners::discrete {

namespace {

support::ClaimResult run(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const auto volumes = claim_volumes(ctx);
  const std::size_t plans = smoothing_claim_plans(ctx);
  const Termination budget = smoothing_claim_budget(ctx);
  support::ClaimResult r;
  support::CsvTable table({"setup", "seed", "steps", "turn_deg", "smoothing_s", "raw_duration_s", "smoothed_duration_s",
                           "overlaps_set", "overlaps"});
  const char* thesis[2][2] = {{"14.4 s", "31.1 s"}, {"13.4 s", "41.6 s"}};
  const double thesis_execution[2] = {31.1, 41.6};
  bool all_faster = true, executions_within = true;
  std::size_t smoothed_count = 0;
  std::vector<std::string> views;  // the 3D views' artifacts
  for (int which = 1; which <= 2; ++which) {
    const scene::Scene& scene = reconstructed_setup(which);
    const SimpleSetup setup = smoothing_claim_setup(ctx, robot, which, volumes);
    const auto runs = run_trials(ctx, setup, "rrt", plans, budget, "setup" + std::to_string(which) + " plans");
    std::vector<PlanSmoothing> smoothings(runs.size());
    std::vector<wpg::Sequence> walks(runs.size());
    support::for_each_item(ctx, "setup" + std::to_string(which) + " smoothing", runs.size(), [&](std::size_t i) {
      if (!runs[i].plan.found) return;
      PlanMotions m = plan_motions(robot, scene, runs[i].plan);
      walks[i] = std::move(m.smoothed);
      smoothings[i] = m.smoothing;
    });
    // The 3D view of the setup's first smoothed plan.
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (runs[i].plan.found) {
        const std::string stem = "setup" + std::to_string(which) + "-walk";
        for (const std::string& a : plan_view_artifacts(ctx, stem, robot, scene, runs[i].plan, walks[i],
                                                        "Setup " + std::to_string(which) + ", smoothed plan (seed " +
                                                            std::to_string(runs[i].plan.seed) + ")"))
          views.push_back(a);
        break;
      }
    double mean_smoothing = 0, mean_execution = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (!runs[i].plan.found) continue;
      const PlanSmoothing& s = smoothings[i];
      ++n;
      mean_smoothing += s.smoothing_time_s;
      mean_execution += s.smoothed_duration_s;
      all_faster = all_faster && s.smoothing_time_s < s.smoothed_duration_s;
      table.add_row({"setup" + std::to_string(which), std::to_string(runs[i].plan.seed),
                     static_cast<long long>(runs[i].plan.steps.size()), scene::total_turn_deg(runs[i].plan),
                     s.smoothing_time_s, s.raw_duration_s,
                     s.smoothed_duration_s, static_cast<long long>(s.overlaps_set),
                     static_cast<long long>(s.result.searches.size())});
    }
    smoothed_count += n;
    if (n) mean_smoothing /= n, mean_execution /= n;
    const std::string name = "setup" + std::to_string(which);
    r.measured[name] = {{"plans", n}, {"mean_smoothing_s", mean_smoothing}, {"mean_execution_s", mean_execution}};
    r.comparisons.push_back({"Setup " + std::to_string(which) + ": mean smoothing time", thesis[which - 1][0],
                             support::format_measured(mean_smoothing) + " s (" + std::to_string(n) + " plans)"});
    const double ratio = mean_execution / thesis_execution[which - 1];
    executions_within = executions_within && n > 0 && ratio <= 1.5;
    r.comparisons.push_back({"Setup " + std::to_string(which) + ": mean execution time of the final motion",
                             std::string(thesis[which - 1][1]) + " (ours within 1.5x)",
                             support::format_measured(mean_execution) + " s (" + support::format_measured(ratio) + "x)"});
    r.ours += (which == 1 ? "" : "; ") + name + ": smoothing " + support::format_measured(mean_smoothing) + " s vs execution " +
              support::format_measured(mean_execution) + " s";
  }
  table.write(ctx.artifact("smoothing.csv"));
  r.artifacts = {"smoothing.csv"};
  r.artifacts.insert(r.artifacts.end(), views.begin(), views.end());
  r.details = "Each plan is an RRT run's (swept-volume approximation, shortened); the smoothing checks the robot's FCL "
              "bodies against the boxes, the soles on the floor against the holes, joint limits and self-collision "
              "at every 5 ms sample of each overlap's window, 12 dichotomy evaluations per overlap at most.";
  if (all_faster && executions_within && smoothed_count == 2 * plans) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = smoothed_count < 2 * plans ? "some runs found no plan to smooth"
               : !all_faster             ? "a smoothing took longer than its motion"
                                         : "a mean execution time is more than 1.5 times the thesis's";
  }
  return r;
}

}  // namespace

support::Claim smoothing_claim() {
  return {"ch5-smoothing", "§5.3.2", "smoothing time vs execution time of the smoothed plans",
          "smoothing shorter than execution in all cases (Setup 1: 14.4 s vs 31.1 s; Setup 2: 13.4 s vs 41.6 s)", run};
}

std::vector<support::Claim> planning_claims() {
  return {rrt_vs_astar_claim(), thousand_trials_claim(), alternation_claim(), smoothing_claim(), stepping_over_claim()};
}

}  // namespace footlab::planners::discrete
