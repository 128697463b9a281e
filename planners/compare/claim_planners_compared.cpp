// planners-compared: every footstep planner of footlab on the same scenes (the reconstructed
// Setups 1 and 2 of §5.3, the room of §6.8, the stepping-over scenes of Fig. 5.8): the discrete
// planners of Ch. 5 (the RRT with its shortening, the RRT with the thesis's stop rule, the
// global RRT, A* and ARA* with the distance-field heuristic; lower legs by the direct distances, the planners' model with its swing
// heights) and the continuous planner of Ch. 6 (RRT-Connect and KPIECE in phase 1). Per scene and
// planner: success, time to the first and the final plan, steps against the best plan any
// planner found, and checks; one OMPL benchmark log per scene and their Planner Arena database.
// Our target (the thesis gives no such comparison): the shortened RRT solves every scene with a
// median number of steps within 1.25 times the best known.
#include <algorithm>
#include <cmath>
#include <map>

#include <unistd.h>

#include "planners/compare/benchmark_log.hpp"
#include "planners/compare/claims.hpp"
#include "planners/continuous/benchmark.hpp"
#include "planners/continuous/pipeline.hpp"
#include "planners/discrete/claim_common.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/text.hpp"

namespace footlab::planners::compare {

namespace {

namespace d = discrete;
namespace c = continuous;

const std::vector<std::string> kScenes = {"setup1-bedroom.json", "setup2-local-minimum.json", "room.json",
                                          "bar-5cm.json",        "cable-10cm.json",           "bar-floor-8cm.json"};

struct Run {
  bool found = false;
  double time_first_s = 0, time_s = 0;
  std::size_t steps = 0;
  std::uint64_t checks = 0;
};

struct Planner {
  std::string name;     // in the report
  std::string planner;  // discrete planner name, or "continuous-<ompl name>"
  bool shorten = true;
};

const std::vector<Planner> kPlanners = {{"rrt", "rrt", true},
                                        {"rrt (thesis's stop rule)", "rrt", false},
                                        {"rrt-global", "rrt-global", true},
                                        {"astar (distance field)", "astar", true},
                                        {"arastar (distance field)", "arastar", true},
                                        {"continuous rrtconnect", "continuous-rrtconnect", true},
                                        {"continuous kpiece", "continuous-kpiece", true}};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("unknown");
}

Run of_discrete(const d::SolveResult& r) {
  Run run;
  run.found = r.plan.found;
  run.time_s = r.plan.time_s;
  run.time_first_s = r.plan.time_first_s.value_or(r.plan.time_s);
  run.steps = r.plan.steps.size();
  run.checks = r.plan.collision_checks;
  return run;
}

LogPlanner log_planner(const Planner& p, const std::vector<Run>& runs, const std::vector<std::string>& settings) {
  LogPlanner l;
  l.name = p.name;
  l.settings = settings;
  l.properties = {{"solved", "BOOLEAN"}, {"time", "REAL"}, {"time first", "REAL"}, {"steps", "INTEGER"},
                  {"collision checks", "INTEGER"}};
  for (const Run& r : runs)
    l.runs.push_back({r.found ? "1" : "0", support::format_measured(r.time_s), support::format_measured(r.time_first_s),
                      std::to_string(r.steps), std::to_string(r.checks)});
  return l;
}

support::ClaimResult run(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const std::size_t seeds = ctx.quick() ? 3 : 10;
  const unsigned continuous_runs = ctx.quick() ? 2 : 5;
  d::Termination rrt_budget, search_budget;
  rrt_budget.max_iterations = ctx.quick() ? 200000 : 1000000;  // RRT extensions and shortening pops
  search_budget.max_iterations = ctx.quick() ? 1500 : 10000;   // A* and ARA* expansions
  rrt_budget.thread_cpu_clock = search_budget.thread_cpu_clock = true;
  const double continuous_limit = ctx.quick() ? 1.0 : 5.0;

  const d::TransitionModel model = d::default_swing_model(robot, ctx.jobs);
  const d::LowerLegModel legs = d::LowerLegModel::direct(robot, model, ctx.jobs);
  const c::ContinuousModel& cmodel = c::default_continuous_model();
  c::seed_ompl(ctx.seed);

  support::ClaimResult r;
  support::CsvTable table({"scene", "planner", "runs", "success_rate", "median_time_first_s", "median_time_s",
                           "median_steps", "best_known_steps", "steps_over_best", "median_checks"});
  support::BarChart chart;
  chart.title = "Median steps over the best plan found, per scene";
  chart.y_label = "median steps / best known";
  for (const Planner& p : kPlanners) chart.groups.push_back({p.name, {}});
  std::vector<std::filesystem::path> logs;
  bool target = true;
  std::string misses;
  for (const std::string& file : kScenes) {
    const scene::Scene scene = scene::read_scene(scene::example_path(file), robot);
    const std::string name = file.substr(0, file.size() - 5);
    chart.categories.push_back(name);
    std::vector<std::vector<Run>> runs(kPlanners.size());
    const d::SimpleSetup setup(robot, scene, model, legs, d::kSetupPointSpacing, ctx.jobs);
    std::optional<c::Checkers> checkers;
    for (std::size_t k = 0; k < kPlanners.size(); ++k) {
      const Planner& p = kPlanners[k];
      if (p.planner.rfind("continuous-", 0) == 0) {
        if (!checkers) checkers.emplace(cmodel, c::obstacles_of(scene));
        for (unsigned i = 0; i < continuous_runs; ++i) {
          c::ContinuousOptions o;
          o.phase_one.planner = p.planner.substr(11);
          o.phase_one.time_limit = continuous_limit;
          o.phase_one.simplify = true;
          o.seed = support::derive_seed(ctx.seed, i);
          const c::ContinuousResult cr = c::plan_continuous(*checkers, scene, o);
          Run run;
          run.found = cr.plan.found;
          run.time_first_s = cr.phase_one.time_s;
          run.time_s = cr.phase_one.time_s + cr.phase_one.simplify_s + cr.phase_two_s;
          run.steps = cr.plan.steps.size();
          run.checks = cr.phase_one.validity_checks;
          runs[k].push_back(run);
        }
        continue;
      }
      d::PlannerSettings settings;
      settings.shorten = p.shorten;
      settings.search.heuristic = d::Heuristic::distance_field;
      const bool search = p.planner == "astar" || p.planner == "arastar";
      const auto solved = d::run_trials(ctx, setup, p.planner, search ? 1 : seeds, search ? search_budget : rrt_budget,
                                        name + ": " + p.name, settings);
      for (const d::SolveResult& s : solved) runs[k].push_back(of_discrete(s));
    }
    std::size_t best = 0;
    for (const auto& rs : runs)
      for (const Run& run : rs)
        if (run.found && (best == 0 || run.steps < best)) best = run.steps;
    BenchmarkLog log;
    log.experiment = "planners-compared " + name;
    log.host = host_name();
    log.date = "-";
    log.setup = "scene examples/" + file + "; discrete: lower legs by direct distances, " + std::to_string(model.size()) +
                " transitions with swing heights, RRT budget " + std::to_string(*rrt_budget.max_iterations) +
                " iterations, A*/ARA* " + std::to_string(*search_budget.max_iterations) +
                " expansions; continuous: phase 1 limit " + support::format_measured(continuous_limit) + " s";
    log.seed = ctx.seed;
    log.time_limit_s = continuous_limit;
    log.runs_per_planner = static_cast<unsigned>(seeds);
    for (std::size_t k = 0; k < kPlanners.size(); ++k) {
      const Planner& p = kPlanners[k];
      std::vector<double> first, final_time, steps, checks;
      std::size_t found = 0;
      for (const Run& run : runs[k]) {
        log.total_s += run.time_s;
        checks.push_back(static_cast<double>(run.checks));
        if (!run.found) continue;
        ++found;
        first.push_back(run.time_first_s), final_time.push_back(run.time_s), steps.push_back(double(run.steps));
      }
      const double rate = runs[k].empty() ? 0 : double(found) / runs[k].size();
      const double ratio = found && best ? median(steps) / best : 0;
      chart.groups[k].values.push_back(ratio);
      table.add_row({name, p.name, static_cast<long long>(runs[k].size()), rate, median(first), median(final_time),
                     median(steps), static_cast<long long>(best), ratio, median(checks)});
      log.planners.push_back(log_planner(p, runs[k], {"planner = " + p.planner, std::string("shorten = ") + (p.shorten ? "1" : "0")}));
      if (k == 0 && !(rate == 1 && ratio <= 1.25)) {
        target = false;
        misses += name + " (success " + support::format_measured(100 * rate) + " %, " + support::format_measured(ratio) + "x); ";
      }
      if (k == 0) r.comparisons.push_back({name + ": shortened RRT, median steps / best known", "<= 1.25 (our target)",
                                          support::format_measured(median(steps)) + " / " + std::to_string(best) + " = " +
                                              support::format_measured(ratio) + ", success " +
                                              support::format_measured(100 * rate) + " %"});
    }
    logs.push_back(ctx.artifact("planners-compared-" + name + ".log"));
    log.write(logs.back());
    r.artifacts.push_back(logs.back().filename().string());
  }
  table.write(ctx.artifact("planners-compared.csv"));
  chart.save(ctx.artifact("planners-compared.svg"));
  c::write_planner_arena_db(logs, ctx.artifact("planners-compared.db"));
  r.artifacts.insert(r.artifacts.begin(), {"planners-compared.svg", "planners-compared.csv", "planners-compared.db"});
  r.measured["scenes"] = kScenes;
  r.measured["budgets"] = {{"rrt_iterations", *rrt_budget.max_iterations},
                           {"search_expansions", *search_budget.max_iterations},
                           {"continuous_phase_one_s", continuous_limit}};
  r.ours = target ? "the shortened RRT solves every scene within 1.25x the best known steps"
                  : "the shortened RRT misses the target on: " + misses;
  r.details = "Every planner on the same scenes and the same transition model; times in each run's thread CPU time "
              "(continuous: wall-clock, OMPL plans in a thread of its own). The table is planners-compared.csv; the "
              "OMPL benchmark logs load into Planner Arena (planners-compared.db).";
  r.verdict = target ? support::Verdict::reproduced : support::Verdict::deviates;
  if (!target) r.reason = "the shortened RRT misses 1.25x the best known steps or fails on: " + misses;
  return r;
}

}  // namespace

support::Claim planners_compared_claim() {
  return {"planners-compared", "§5.3-5.4, §6.8", "Every footstep planner on the same scenes",
          "(no number in the thesis; its plans are \"not really optimal in terms of number of steps\", §5.4) our target: "
          "the shortened RRT solves every scene with at most 1.25 times the fewest steps any planner found",
          run};
}

std::vector<support::Claim> claims() { return {planners_compared_claim()}; }

}  // namespace footlab::planners::compare
