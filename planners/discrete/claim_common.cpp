#include "planners/discrete/claim_common.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>

#include "planners/discrete/solve_result_json.hpp"
#include "support/rng.hpp"

namespace footlab::planners::discrete {

std::shared_ptr<const SweptVolumes> claim_volumes(const support::ClaimContext& ctx, double* seconds,
                                                  bool swing_heights) {
  static std::mutex mutex;
  static std::map<std::pair<bool, bool>, std::pair<std::shared_ptr<const SweptVolumes>, double>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& entry = cache[{ctx.quick(), swing_heights}];
  if (!entry.first) {
    const robot::Robot& robot = robot::default_robot();
    const auto t0 = std::chrono::steady_clock::now();
    SweptBuildOptions options;
    options.coarse = ctx.quick();
    options.meshes = false;  // meshed on demand, by the mesh mode only
    options.seed = ctx.seed;
    options.jobs = ctx.jobs;
    options.progress = ctx.progress;
    options.distributor = support::shared_distributor(ctx, "swept volumes of the planning claims");
    const TransitionModel model = swing_heights
                                      ? default_swing_model(robot, ctx.jobs)
                                      : TransitionModel(default_transition_model(robot, ctx.jobs), robot.gait.via_z);
    entry.first = std::make_shared<const SweptVolumes>(SweptVolumes::build(robot, model, options));
    entry.second = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (seconds) *seconds = entry.second;
  return entry.first;
}

const scene::Scene& reconstructed_setup(int which) {
  static const scene::Scene one = scene::read_scene(scene::example_path("setup1-bedroom.json"));
  static const scene::Scene two = scene::read_scene(scene::example_path("setup2-local-minimum.json"));
  return which == 1 ? one : two;
}

TrialSummary summarise(const std::vector<SolveResult>& runs) {
  TrialSummary s;
  s.trials = runs.size();
  std::vector<double> times, iterations, steps, checks, times_first, checks_first;
  for (const SolveResult& r : runs) {
    times.push_back(r.plan.time_s);
    checks.push_back(static_cast<double>(r.plan.collision_checks));
    s.exact_rejections += r.plan.exact_rejections;
    iterations.push_back(static_cast<double>(r.iterations));
    s.mean_time_s += r.plan.time_s / runs.size();
    s.mean_checks += static_cast<double>(r.plan.collision_checks) / runs.size();
    s.max_time_s = std::max(s.max_time_s, r.plan.time_s);
    if (!r.plan.found) continue;
    ++s.successes;
    s.mean_steps += static_cast<double>(r.plan.steps.size());
    s.mean_turn_deg += scene::total_turn_deg(r.plan);
    steps.push_back(static_cast<double>(r.plan.steps.size()));
    s.mean_steps_first += static_cast<double>(r.plan.steps_first.value_or(r.plan.steps.size()));
    times_first.push_back(r.plan.time_first_s.value_or(r.plan.time_s));
    s.mean_time_first_s += times_first.back();
    checks_first.push_back(static_cast<double>(r.plan.checks_first.value_or(r.plan.collision_checks)));
    s.mean_checks_first += checks_first.back();
  }
  if (s.successes) s.mean_steps /= s.successes, s.mean_turn_deg /= s.successes, s.mean_steps_first /= s.successes, s.mean_checks_first /= s.successes, s.mean_time_first_s /= s.successes;
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
  };
  s.median_time_s = median(times);
  s.median_iterations = median(iterations);
  s.median_steps = median(steps);
  s.median_checks = median(checks);
  s.median_time_first_s = median(times_first);
  s.median_checks_first = median(checks_first);
  return s;
}

std::vector<SolveResult> run_trials(const support::ClaimContext& ctx, const SimpleSetup& setup,
                                    const std::string& planner, std::size_t count, const Termination& termination,
                                    const std::string& label, const PlannerSettings& settings) {
  return support::map_items<SolveResult>(ctx, label, count, [&](std::size_t i) {
    return setup.solve(planner, support::derive_seed(ctx.seed, i), termination, settings);
  });
}

support::CsvTable runs_table() {
  return support::CsvTable({"setup", "planner", "seed", "found", "status", "time_s", "steps", "collision_checks",
                            "tree_nodes", "iterations", "steps_first", "time_first_s", "checks_first", "exact_checks", "exact_rejections", "turn_deg"});
}

void add_runs(support::CsvTable& table, const std::string& setup, const std::vector<SolveResult>& runs) {
  for (const SolveResult& r : runs)
    table.add_row({setup, r.plan.planner, std::to_string(r.plan.seed), r.plan.found ? "true" : "false",
                   std::string(to_string(r.status)), r.plan.time_s, static_cast<long long>(r.plan.steps.size()),
                   static_cast<long long>(r.plan.collision_checks), static_cast<long long>(r.plan.tree_nodes),
                   static_cast<long long>(r.iterations),
                   r.plan.steps_first ? std::to_string(*r.plan.steps_first) : std::string(),
                   r.plan.time_first_s ? support::CsvTable::Cell(*r.plan.time_first_s) : support::CsvTable::Cell(std::string()),
                   r.plan.checks_first ? std::to_string(*r.plan.checks_first) : std::string(),
                   static_cast<long long>(r.plan.exact_checks), static_cast<long long>(r.plan.exact_rejections),
                   scene::total_turn_deg(r.plan)});
}

}  // namespace footlab::planners::discrete
