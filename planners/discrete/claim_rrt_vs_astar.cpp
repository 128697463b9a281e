// Claim ch5-rrt-vs-astar (§5.3.1, Fig. 5.5): on Setup 1 (few local minima) RRT and A* take
// similar times and A* finds fewer steps; on Setup 2 (a strong local minimum) A* fails within
// the budget while RRT always succeeds (29.8 s on average on the thesis's machine). Beside it,
// A* and ARA* with the distance field (§5.3.1's "mobile robot" heuristic, distance_field.hpp).
#include <cmath>
#include <iterator>

#include "planners/discrete/claim_common.hpp"
#include "planners/discrete/planning_claims.hpp"
#include "planners/discrete/solve_result_json.hpp"
#include "planners/scene/render.hpp"
#include "support/text.hpp"

namespace footlab::planners::discrete {

namespace {

// The searches of each setup: A* and ARA* with the thesis's Euclidean heuristic and with the
// distance field (distance_field.hpp).
struct SearchRun {
  const char* planner;
  Heuristic heuristic;
  std::string label() const { return std::string(planner) + "-" + to_string(heuristic); }
};
const SearchRun kSearches[] = {{"astar", Heuristic::euclidean},
                               {"astar", Heuristic::distance_field},
                               {"arastar", Heuristic::euclidean},
                               {"arastar", Heuristic::distance_field}};
constexpr std::size_t kSearchCount = std::size(kSearches);

// Our targets beyond the thesis's reading: with the distance field, A* within 3x the RRT's
// median time on Setup 1, and A* and ARA* solving Setup 2 within 10 s (the field's build
// included).
constexpr double kSetup1Target = 3, kSetup2TargetS = 10;

struct SetupResult {
  TrialSummary rrt;
  SolveResult search[kSearchCount];
  double field_build_s = 0;
  std::size_t field_blocked_cells = 0;
  // The first plan's time (ARA*: its first published solution), with the field's build when the
  // search uses the field.
  double first_time_s(std::size_t k) const {
    const SolveResult& r = search[k];
    const double t = !r.anytime.empty() ? r.anytime.front().time_s : r.plan.time_s;
    return t + (kSearches[k].heuristic == Heuristic::distance_field ? field_build_s : 0);
  }
};

support::Json search_json(const SetupResult& s, std::size_t k) {
  const SolveResult& r = s.search[k];
  return {{"found", r.plan.found}, {"status", to_string(r.status)}, {"expansions", r.iterations},
          {"cpu_time_s", r.plan.time_s}, {"first_time_s", s.first_time_s(k)},
          {"first_steps", r.anytime.empty() ? (r.plan.found ? r.plan.steps.size() : 0) : r.anytime.front().cost},
          {"steps", r.plan.steps.size()}, {"checks", r.plan.collision_checks}, {"states", r.plan.tree_nodes}};
}

std::string found_in(const SetupResult& s, std::size_t k) {
  const SolveResult& r = s.search[k];
  if (!r.plan.found) return "not found (" + std::string(to_string(r.status)) + ", " + std::to_string(r.iterations) + " expansions)";
  return std::to_string(r.plan.steps.size()) + " steps, " + support::format_measured(s.first_time_s(k)) + " s, " +
         std::to_string(r.iterations) + " expansions";
}

support::ClaimResult run(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  double build_s = 0;
  const auto volumes = claim_volumes(ctx, &build_s);
  const std::size_t seeds = ctx.quick() ? 6 : 30;
  Termination rrt_budget, search_budget;
  rrt_budget.time_limit_s = ctx.quick() ? 5.0 : 60.0;
  // A* and ARA* within a budget of expansions: the same plan, found or not, on any machine; their
  // times are reported beside it (the solving thread's CPU time). The budgets are about the CPU
  // budgets of 10 s and 60 s they replace (8,000 expansions of 265 checks per second here).
  search_budget.max_iterations = ctx.quick() ? 100000 : 500000;
  // The RRT's budget and every time in the solving thread's CPU time, which the machine's load
  // does not change.
  rrt_budget.thread_cpu_clock = search_budget.thread_cpu_clock = true;

  support::ClaimResult r;
  support::CsvTable table = runs_table();
  SetupResult results[2];
  for (int which = 1; which <= 2; ++which) {
    SetupResult& res = results[which - 1];
    const scene::Scene& scene = reconstructed_setup(which);
    const SimpleSetup setup(robot, scene, model_of(*volumes), LowerLegModel::approximate(volumes), kSetupPointSpacing,
                            ctx.jobs);
    const std::string name = "setup" + std::to_string(which);
    const auto runs = run_trials(ctx, setup, "rrt", seeds, rrt_budget, name + " rrt");
    res.rrt = summarise(runs);
    add_runs(table, name, runs);
    res.field_blocked_cells = setup.distance_field(&res.field_build_s)->blocked_cells();
    const auto searches = support::map_items<SolveResult>(ctx, name + " searches", kSearchCount, [&](std::size_t k) {
      PlannerSettings settings;
      settings.search.heuristic = kSearches[k].heuristic;
      return setup.solve(kSearches[k].planner, ctx.seed, search_budget, settings);
    });
    std::vector<SolveResult> labelled(searches.begin(), searches.end());
    for (std::size_t k = 0; k < kSearchCount; ++k) {
      res.search[k] = searches[k];
      labelled[k].plan.planner = kSearches[k].label();
    }
    add_runs(table, name, labelled);
    for (const SolveResult& run : {runs.front(), labelled[0], labelled[1]}) {
      const std::string file = name + "-" + run.plan.planner + ".svg";
      scene::render_scene(ctx.artifact(file), scene, robot, &run.plan);
      r.artifacts.push_back(file);
    }
    support::Json measured = {{"obstacle_points", setup.points().size()},
                              {"distance_field", {{"build_s", res.field_build_s}, {"blocked_cells", res.field_blocked_cells}}},
                              {"rrt", {{"trials", seeds}, {"success_rate", res.rrt.success_rate()},
                                       {"mean_time_s", res.rrt.mean_time_s}, {"median_time_s", res.rrt.median_time_s},
                                       {"mean_steps", res.rrt.mean_steps}, {"mean_checks", res.rrt.mean_checks}}}};
    for (std::size_t k = 0; k < kSearchCount; ++k) measured[kSearches[k].label()] = search_json(res, k);
    r.measured[name] = measured;
  }
  table.write(ctx.artifact("runs.csv"));
  r.artifacts.push_back("runs.csv");
  r.measured["budgets"] = {{"rrt_cpu_s", *rrt_budget.time_limit_s}, {"search_expansions", *search_budget.max_iterations}};
  r.measured["swept_volume_build_s"] = build_s;

  const SetupResult& s1 = results[0];
  const SetupResult& s2 = results[1];
  const SolveResult& a1 = s1.search[0];  // A*, Euclidean: the thesis's
  const SolveResult& f1 = s1.search[1];  // A*, distance field
  // The thesis's reading. Setup 1: "approximately the same" time, A* fewer steps. We call times
  // similar within a factor of 10 of each other (the thesis gives no number).
  const double ratio = a1.plan.found && s1.rrt.median_time_s > 0 ? a1.plan.time_s / s1.rrt.median_time_s : 0;
  const bool similar = a1.plan.found && ratio <= 10 && ratio >= 0.1;
  const bool fewer = a1.plan.found && s1.rrt.successes > 0 && a1.plan.steps.size() <= s1.rrt.mean_steps;
  const bool astar_fails = !s2.search[0].plan.found;
  const bool rrt_always = s2.rrt.successes == s2.rrt.trials;
  // Our targets.
  const double field_ratio = f1.plan.found && s1.rrt.median_time_s > 0 ? s1.first_time_s(1) / s1.rrt.median_time_s : 0;
  const bool field_fast = f1.plan.found && field_ratio <= kSetup1Target;
  const bool astar_field_solves = s2.search[1].plan.found && s2.first_time_s(1) <= kSetup2TargetS;
  const bool arastar_field_solves = s2.search[3].plan.found && s2.first_time_s(3) <= kSetup2TargetS;
  const std::string budget = std::to_string(*search_budget.max_iterations) + " expansions";
  r.comparisons = {
      {"Setup 1: A* (Euclidean) time / RRT median time", "about 1", a1.plan.found ? support::format_measured(ratio) : "A* not found"},
      {"Setup 1: steps A* (Euclidean) vs RRT mean", "A* fewer",
       std::to_string(a1.plan.steps.size()) + " vs " + support::format_measured(s1.rrt.mean_steps)},
      {"Setup 2: A* (Euclidean) within the budget", "fails", (astar_fails ? "fails (" : "found (") + budget + ")"},
      {"Setup 2: RRT success", "always", std::to_string(s2.rrt.successes) + "/" + std::to_string(s2.rrt.trials)},
      {"Setup 2: RRT mean time", "29.8 s (Xeon 2.0 GHz, swept volumes)", support::format_measured(s2.rrt.mean_time_s) + " s"},
      {"Setup 2: RRT mean steps", "-", support::format_measured(s2.rrt.mean_steps)},
      {"Setup 1: A* (distance field, build included) time / RRT median time", "target <= 3",
       f1.plan.found ? support::format_measured(field_ratio) : "A* not found"},
      {"Setup 2: A* (distance field) within 10 s", "target: solves", found_in(s2, 1)},
      {"Setup 2: ARA* (distance field) first plan within 10 s", "target: solves", found_in(s2, 3)}};
  for (int which = 1; which <= 2; ++which)
    for (std::size_t k = 0; k < kSearchCount; ++k)
      if (!(which == 2 && (k == 1 || k == 3)))
        r.comparisons.push_back({"Setup " + std::to_string(which) + ": " + kSearches[k].label(), "-", found_in(results[which - 1], k)});
  r.ours = "Setup 1: A*/RRT time " + support::format_measured(ratio) + " (distance field " + support::format_measured(field_ratio) +
           "), steps " + std::to_string(a1.plan.steps.size()) + " vs " + support::format_measured(s1.rrt.mean_steps) +
           "; Setup 2: A* " + (astar_fails ? "fails" : "finds") + ", with the field " + found_in(s2, 1) + ", RRT " +
           std::to_string(s2.rrt.successes) + "/" + std::to_string(s2.rrt.trials) + " in " +
           support::format_measured(s2.rrt.mean_time_s) + " s mean";
  r.details = "Reconstructed setups (examples/, docs/discrete.md), obstacle points every " + support::format_measured(kSetupPointSpacing) +
              " m, lower legs by the swept-volume approximation (" + (ctx.quick() ? "coarse build" : "full build") +
              "), " + std::to_string(seeds) + " RRT seeds per setup within " + support::format_measured(*rrt_budget.time_limit_s) +
              " s of CPU time; A* and ARA* deterministic within " + budget +
              ", with the thesis's Euclidean heuristic and with the distance field (docs/discrete.md); times are the solving "
              "thread's CPU time, those with the field include its build (once per scene and goal: " +
              support::format_measured(s1.field_build_s) + " s on Setup 1, " + support::format_measured(s2.field_build_s) +
              " s on Setup 2).";
  if (similar && fewer && astar_fails && rrt_always && field_fast && astar_field_solves && arastar_field_solves) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = std::string(similar ? "" : "Setup 1 times not within a factor 10; ") + (fewer ? "" : "A* not fewer steps on Setup 1; ") +
               (astar_fails ? "" : "A* (Euclidean) solved Setup 2 within the budget; ") +
               (rrt_always ? "" : "RRT failed some Setup 2 runs; ") +
               (field_fast ? "" : "A* with the distance field not within 3x the RRT on Setup 1; ") +
               (astar_field_solves ? "" : "A* with the distance field did not solve Setup 2 within 10 s; ") +
               (arastar_field_solves ? "" : "ARA* with the distance field did not solve Setup 2 within 10 s; ");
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
