// ch6-planners (§6.8, Figs. 6.18 and 6.19): four OMPL planners on the reconstructed room, 8
// consecutive random goals, N runs per goal and planner: the mean phase-1 time and the mean
// number of steps per goal, goals sorted by difficulty. Runs through ompl::tools::Benchmark: the
// OMPL logs and the Planner Arena database are artifacts.
#include <algorithm>
#include <map>
#include <numeric>

#include "planners/continuous/benchmark.hpp"
#include "planners/continuous/claims.hpp"
#include "planners/continuous/room_goals.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/files.hpp"
#include "support/text.hpp"
#include "support/timing.hpp"

namespace footlab::planners::continuous {

// A run as JSON (every number exact through CBOR): how a goal's runs travel between the copies.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BenchmarkRun, solved, steps_complete, time_s, phase_two_s, steps, cpu_s)

namespace {

const std::vector<std::string> kPlanners = {"rrtconnect", "kpiece", "prm", "sbl"};

struct Cell {
  double mean_time = 0, mean_cpu = 0, success = 0, mean_steps = 0;
  std::size_t runs = 0, complete = 0;
};

support::ClaimResult run(const support::ClaimContext& ctx) {
  const unsigned runs = ctx.quick() ? 3 : 10;
  const double time_limit = ctx.quick() ? 0.5 : 2;
  const ContinuousModel& model = default_continuous_model();
  const scene::Scene room = scene::read_scene(examples_dir() / "room.json");
  const Checkers checkers(model, obstacles_of(room));
  seed_ompl(ctx.seed);
  const std::vector<RoomGoal> goals = random_goals(checkers, room, 8, ctx.seed);

  // table[g][p]. The goals are shared with the other copies of the run under mpirun (one
  // thread: the runs are timed): a goal's runs and its OMPL log travel to every copy, and the
  // copy that writes the report writes the log.
  std::vector<std::vector<Cell>> table(goals.size(), std::vector<Cell>(kPlanners.size()));
  std::vector<std::filesystem::path> logs;
  for (std::size_t g = 0; g < goals.size(); ++g)
    logs.push_back(ctx.artifact("ch6-planners-goal" + std::to_string(g + 1) + ".log"));
  support::ClaimContext serial = ctx;
  serial.jobs = 1;
  auto compute = [&](std::size_t g) {
    BenchmarkRequest req;
    req.experiment = "room goal " + std::to_string(g + 1);
    req.planners = kPlanners;
    req.runs = runs;
    req.time_limit = time_limit;
    const BenchmarkExperiment e = run_benchmark(checkers, goals[g].start_config, goals[g].start, goals[g].goal, req, logs[g]);
    return support::Json{{"runs", e.runs}, {"log", support::read_file(logs[g])}};
  };
  auto accept = [&](std::size_t g, const support::Json& j) {
    support::write_file_atomic(logs[g], j.at("log").get<std::string>());
    const auto by_planner = j.at("runs").get<std::map<std::string, std::vector<BenchmarkRun>>>();
    for (std::size_t p = 0; p < kPlanners.size(); ++p) {
      Cell& c = table[g][p];
      const std::vector<BenchmarkRun>& rs = by_planner.at(kPlanners[p]);
      double t = 0, cpu = 0, steps = 0, solved = 0;
      for (const BenchmarkRun& r : rs) {
        t += r.time_s;  // a failed run counts with the time it used (the limit)
        cpu += r.cpu_s;
        solved += r.solved;
        if (r.steps_complete) steps += double(r.steps), ++c.complete;
      }
      c.runs = rs.size();
      c.mean_time = t / double(rs.size());
      c.mean_cpu = cpu / double(rs.size());
      c.success = solved / double(rs.size());
      c.mean_steps = c.complete ? steps / double(c.complete) : 0;
    }
  };
  support::share_items(serial, "ch6-planners goals", goals.size(), compute, accept);
  write_planner_arena_db(logs, ctx.artifact("ch6-planners.db"));

  // Goals by increasing difficulty: the mean phase-1 time over the planners.
  std::vector<std::size_t> order(goals.size());
  std::iota(order.begin(), order.end(), 0);
  auto difficulty = [&](std::size_t g) {
    double s = 0;
    for (const Cell& c : table[g]) s += c.mean_time;
    return s;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return difficulty(a) < difficulty(b); });

  support::CsvTable csv({"rank", "goal", "goal_x", "goal_y", "planner", "runs", "success", "mean_phase1_s", "runs_with_steps", "mean_steps"});
  support::LinePlot times, steps;
  times.title = "phase 1 time per goal (Fig. 6.18)", times.x_label = "goal (by increasing difficulty)", times.y_label = "mean time (s)";
  steps.title = "steps per goal (Fig. 6.19)", steps.x_label = times.x_label, steps.y_label = "mean number of steps";
  // Steps are averaged over the goals where some run completed phase 2 (others have none).
  std::vector<double> mean_time(kPlanners.size(), 0), mean_cpu(kPlanners.size(), 0), mean_steps(kPlanners.size(), 0), success(kPlanners.size(), 0);
  std::vector<std::size_t> goals_with_steps(kPlanners.size(), 0);
  for (std::size_t p = 0; p < kPlanners.size(); ++p) {
    std::vector<double> x, ty, sy;
    for (std::size_t rank = 0; rank < order.size(); ++rank) {
      const std::size_t g = order[rank];
      const Cell& c = table[g][p];
      csv.add_row({static_cast<long long>(rank + 1), static_cast<long long>(g + 1), goals[g].goal.centre.x, goals[g].goal.centre.y,
                   kPlanners[p], static_cast<long long>(c.runs), c.success, c.mean_time, static_cast<long long>(c.complete), c.mean_steps});
      x.push_back(rank + 1), ty.push_back(c.mean_time), sy.push_back(c.mean_steps);
      mean_time[p] += c.mean_time / order.size();
      mean_cpu[p] += c.mean_cpu / order.size();
      if (c.complete) mean_steps[p] += c.mean_steps, ++goals_with_steps[p];
      success[p] += c.success / order.size();
    }
    if (goals_with_steps[p]) mean_steps[p] /= goals_with_steps[p];
    times.add(kPlanners[p], x, ty);
    steps.add(kPlanners[p], x, sy);
  }
  csv.write(ctx.artifact("ch6-planners.csv"));
  times.save(ctx.artifact("ch6-planners-time.png"));
  steps.save(ctx.artifact("ch6-planners-steps.png"));

  support::ClaimResult r;
  r.artifacts = {"ch6-planners.csv", "ch6-planners-time.png", "ch6-planners-steps.png", "ch6-planners.db"};
  for (std::size_t g = 0; g < goals.size(); ++g) r.artifacts.push_back("ch6-planners-goal" + std::to_string(g + 1) + ".log");
  auto index = [](const std::string& n) { return std::find(kPlanners.begin(), kPlanners.end(), n) - kPlanners.begin(); };
  const std::size_t rc = index("rrtconnect"), kp = index("kpiece");
  // Steps are compared on the goals where both planners completed some run: each planner's mean
  // over its own solved goals would set KPIECE's easy goals against RRT-Connect's hard ones.
  double paired_rc = 0, paired_kp = 0;
  std::size_t paired = 0;
  for (std::size_t g = 0; g < goals.size(); ++g)
    if (table[g][rc].complete && table[g][kp].complete) paired_rc += table[g][rc].mean_steps, paired_kp += table[g][kp].mean_steps, ++paired;
  if (paired) paired_rc /= paired, paired_kp /= paired;
  using support::format_measured;
  for (std::size_t p = 0; p < kPlanners.size(); ++p) {
    r.comparisons.push_back({kPlanners[p] + ": mean phase-1 CPU time over the goals (wall)",
                             p == rc || p == kp ? "< 0.5 s" : "slower than RRT-Connect and KPIECE",
                             format_measured(mean_cpu[p]) + " s (" + format_measured(mean_time[p]) + " s; success " +
                                 format_measured(100 * success[p], 2) + " %)"});
    r.comparisons.push_back({kPlanners[p] + ": mean number of steps (its solved goals)", "-", format_measured(mean_steps[p])});
    r.measured[kPlanners[p]] = {{"mean_phase1_s", mean_time[p]}, {"mean_phase1_cpu_s", mean_cpu[p]},
                                {"mean_steps", mean_steps[p]}, {"success", success[p]}};
  }
  r.comparisons.push_back({"mean steps on the " + std::to_string(paired) + " goals both solved: KPIECE / RRT-Connect", "more than RRT-Connect",
                           paired ? format_measured(paired_kp) + " / " + format_measured(paired_rc) : "no goal solved by both"});
  r.measured["paired_goals"] = paired;
  r.measured["paired_mean_steps"] = {{"rrtconnect", paired_rc}, {"kpiece", paired_kp}};
  r.measured["runs_per_goal"] = runs;
  r.measured["time_limit_s"] = time_limit;
  // CPU times, so that the machine's load does not order the planners; within 10 % of each other
  // two means are a tie (support/timing.hpp), which does not count against "the fastest".
  const bool fast = mean_cpu[rc] < 0.5 && mean_cpu[kp] < 0.5;
  const bool fastest =
      support::not_slower(std::max(mean_cpu[rc], mean_cpu[kp]), std::min(mean_cpu[index("prm")], mean_cpu[index("sbl")]));
  const bool more_steps = paired > 0 && paired_kp > paired_rc;
  r.ours = "mean phase 1 (CPU): RRT-Connect " + format_measured(mean_cpu[rc]) + " s, KPIECE " + format_measured(mean_cpu[kp]) + " s, PRM " +
           format_measured(mean_cpu[index("prm")]) + " s, SBL " + format_measured(mean_cpu[index("sbl")]) + " s; steps on " +
           std::to_string(paired) + " goals both solved: RRT-Connect " + format_measured(paired_rc) + ", KPIECE " + format_measured(paired_kp);
  r.verdict = fast && fastest && more_steps ? support::Verdict::reproduced : support::Verdict::deviates;
  if (r.verdict != support::Verdict::reproduced) {
    std::vector<std::string> misses;
    if (!fast) misses.push_back("RRT-Connect or KPIECE is not under 0.5 s on average");
    if (!fastest) misses.push_back("RRT-Connect and KPIECE are not the two fastest (ties within 10 % allowed)");
    if (!more_steps)
      misses.push_back(paired ? "KPIECE's paths do not lead to more steps than RRT-Connect's on the goals both solved"
                              : "no goal was solved by both RRT-Connect and KPIECE");
    for (const std::string& m : misses) r.reason += (r.reason.empty() ? "" : "; ") + m;
  }
  r.details = "Room: examples/room.json, a reconstruction (Fig. 6.17 is missing from our copy). " + std::to_string(goals.size()) +
              " consecutive random goals (seeded), " + std::to_string(runs) + " runs per goal and planner, time limit " + format_measured(time_limit) +
              " s per run (a failed run counts with the time it used), the planners in interleaved rounds (each once a round). Phase 1 is timed by ompl::tools::Benchmark (wall) and "
              "by the process's CPU time around each run (OMPL solves in a thread of its own; nothing else runs then): the "
              "verdict compares the CPU means, two within 10 % of each other being a tie; phase 2 (Algorithm 4) "
              "runs after every solved run on the path simplified by OMPL and turned along its motion (§6.6: Φ's parts are thin across its axis, so raw planner paths give many tiny lateral steps), and gives the steps. The thesis's machine: two Intel i7 1.60 GHz CPUs.";
  return r;
}

}  // namespace

support::Claim planners_claim() {
  return {"ch6-planners", "§6.8, Figs. 6.18-6.19", "OMPL planners on the hybrid bounding box",
          "RRT-Connect and KPIECE are the fastest (both under 0.5 s on average over 8 random goals); KPIECE's paths lead to more steps",
          run};
}

}  // namespace footlab::planners::continuous
