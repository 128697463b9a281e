// ch6-planners (§6.8, Figs. 6.18 and 6.19): four OMPL planners on the reconstructed room, 8
// consecutive random goals, N runs per goal and planner: the mean phase-1 time and the mean
// number of steps per goal, goals sorted by difficulty. Runs through ompl::tools::Benchmark: the
// OMPL logs and the Planner Arena database are artifacts. The verdict decides each statement by a
// 95 % interval (support/ratio_estimate.hpp): the CPU-time ratios on paired rounds with a 10 % tie,
// the steps' ratio over the goals both planners completed; an interval across its threshold
// leaves the statement undecided (deviates, with that reason), never ordered by chance.
#include <algorithm>
#include <map>
#include <numeric>

#include "planners/continuous/benchmark.hpp"
#include "planners/continuous/claims.hpp"
#include "planners/continuous/room_goals.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/ratio_estimate.hpp"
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
  // Rounds: every planner once per round at each goal, side by side. The thesis ran 10; the
  // verdict's intervals (below) say whether that is enough to order the planners.
  const unsigned runs = ctx.quick() ? 5 : 10;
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
  std::vector<std::vector<std::vector<BenchmarkRun>>> all_runs(goals.size(), std::vector<std::vector<BenchmarkRun>>(kPlanners.size()));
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
      const std::vector<BenchmarkRun>& rs = all_runs[g][p] = by_planner.at(kPlanners[p]);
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
  using support::Decision;
  using support::format_estimate;
  using support::format_measured;
  // Phase 1's CPU time of planner p in round k, averaged over the goals (a failed run counts with
  // the time it used). The planners of a round ran side by side at each goal, so the ratio of two
  // planners' means is estimated on paired rounds.
  auto round_means = [&](std::size_t p) {
    std::vector<double> t(runs, 0);
    for (std::size_t g = 0; g < goals.size(); ++g)
      for (std::size_t k = 0; k < runs; ++k) t[k] += all_runs[g][p].at(k).cpu_s / double(goals.size());
    return t;
  };
  std::vector<std::vector<double>> rounds;
  for (std::size_t p = 0; p < kPlanners.size(); ++p) rounds.push_back(round_means(p));
  // Steps are compared on the goals where both planners completed phase 2 in two runs at least
  // (each planner's mean over its own solved goals would set KPIECE's easy goals against
  // RRT-Connect's hard ones), as the ratio of the sums of the goals' mean steps.
  std::vector<std::vector<double>> steps_kp, steps_rc;
  auto completed_steps = [&](std::size_t g, std::size_t p) {
    std::vector<double> v;
    for (const BenchmarkRun& run : all_runs[g][p])
      if (run.steps_complete) v.push_back(double(run.steps));
    return v;
  };
  double paired_rc = 0, paired_kp = 0;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    std::vector<double> a = completed_steps(g, kp), b = completed_steps(g, rc);
    if (a.size() < 2 || b.size() < 2) continue;
    paired_kp += table[g][kp].mean_steps, paired_rc += table[g][rc].mean_steps;
    steps_kp.push_back(std::move(a)), steps_rc.push_back(std::move(b));
  }
  const std::size_t paired = steps_kp.size();
  if (paired) paired_rc /= double(paired), paired_kp /= double(paired);

  for (std::size_t p = 0; p < kPlanners.size(); ++p) {
    r.comparisons.push_back({kPlanners[p] + ": mean phase-1 CPU time over the goals [95 % interval] (wall)",
                             p == rc || p == kp ? "< 0.5 s" : "slower than RRT-Connect and KPIECE",
                             format_estimate(support::mean_estimate(rounds[p])) + " s (" + format_measured(mean_time[p]) +
                                 " s; success " + format_measured(100 * success[p], 2) + " %)"});
    r.comparisons.push_back({kPlanners[p] + ": mean number of steps (its solved goals)", "-", format_measured(mean_steps[p])});
    r.measured[kPlanners[p]] = {{"mean_phase1_s", mean_time[p]}, {"mean_phase1_cpu_s", mean_cpu[p]},
                                {"mean_steps", mean_steps[p]}, {"success", success[p]}, {"round_mean_cpu_s", rounds[p]}};
  }
  // The thesis's three statements, each decided only when its 95 % interval lies on one side of
  // the threshold; two mean times within 10 % of each other are a tie (support/timing.hpp), which
  // does not count against "the fastest"; steps within 10 % are not "more".
  std::vector<std::string> against, undecided;
  auto note = [&](Decision d, bool wanted_yes, const std::string& what) {
    if (d == Decision::undecided) undecided.push_back(what);
    else if ((d == Decision::yes) != wanted_yes) against.push_back(what);
  };
  for (const std::size_t p : {rc, kp}) {
    const support::Estimate e = support::mean_estimate(rounds[p]);
    note(support::above(e, 0.5), false, kPlanners[p] + " under 0.5 s (" + format_estimate(e) + " s)");
  }
  support::Json ratios = support::Json::object();
  for (const std::size_t a : {rc, kp})
    for (const std::size_t b : {index("prm"), index("sbl")}) {
      const support::Estimate e = support::paired_ratio(rounds[a], rounds[b]);
      const Decision slower = support::above(e, 1 + support::kTimingTie);
      const std::string order = slower == Decision::yes ? "slower" : slower == Decision::no ? "not slower (faster or tied)" : "undecided";
      r.comparisons.push_back({"CPU time " + kPlanners[a] + " / " + kPlanners[b] + " (paired rounds) [95 % interval]",
                               "<= 1.1 (not slower)", format_estimate(e) + ": " + order});
      ratios[kPlanners[a] + "/" + kPlanners[b]] = {{"ratio", e.value}, {"lo", e.lo}, {"hi", e.hi}, {"slower", support::to_string(slower)}};
      note(slower, false, kPlanners[a] + " not slower than " + kPlanners[b] + " (CPU ratio " + format_estimate(e) + ")");
    }
  r.measured["cpu_ratios"] = ratios;
  if (paired) {
    const support::Estimate e = support::ratio_of_group_means(steps_kp, steps_rc);
    const Decision more = support::above(e, 1 + support::kTimingTie);
    r.comparisons.push_back({"steps KPIECE / RRT-Connect on the " + std::to_string(paired) + " goals both completed (2 runs at least) [95 % interval]",
                             "> 1.1 (more steps)", format_estimate(e) + " (" + format_measured(paired_kp) + " / " + format_measured(paired_rc) + ")"});
    r.measured["steps_ratio"] = {{"ratio", e.value}, {"lo", e.lo}, {"hi", e.hi}, {"more", support::to_string(more)}};
    note(more, true, "KPIECE's paths lead to more steps than RRT-Connect's (ratio " + format_estimate(e) + ")");
  } else {
    r.comparisons.push_back({"steps KPIECE / RRT-Connect", "> 1.1 (more steps)", "no goal completed twice by both"});
    undecided.push_back("KPIECE's steps against RRT-Connect's: no goal completed twice by both");
  }
  r.measured["paired_goals"] = paired;
  r.measured["paired_mean_steps"] = {{"rrtconnect", paired_rc}, {"kpiece", paired_kp}};
  r.measured["runs_per_goal"] = runs;
  r.measured["time_limit_s"] = time_limit;
  r.measured["against"] = against;
  r.measured["undecided"] = undecided;
  r.ours = "mean phase 1 (CPU): RRT-Connect " + format_measured(mean_cpu[rc]) + " s, KPIECE " + format_measured(mean_cpu[kp]) + " s, PRM " +
           format_measured(mean_cpu[index("prm")]) + " s, SBL " + format_measured(mean_cpu[index("sbl")]) + " s; steps on " +
           std::to_string(paired) + " goals both completed: RRT-Connect " + format_measured(paired_rc) + ", KPIECE " + format_measured(paired_kp);
  r.verdict = against.empty() && undecided.empty() ? support::Verdict::reproduced : support::Verdict::deviates;
  for (const std::string& m : against) r.reason += (r.reason.empty() ? "does not hold: " : "; ") + m;
  if (!undecided.empty()) {
    r.reason += std::string(r.reason.empty() ? "" : ". ") + "Not decided by " + std::to_string(runs) + " rounds (the interval straddles the threshold): ";
    for (std::size_t i = 0; i < undecided.size(); ++i) r.reason += (i ? "; " : "") + undecided[i];
  }
  r.details = "Room: examples/room.json, a reconstruction (Fig. 6.17 is missing from our copy). " + std::to_string(goals.size()) +
              " consecutive random goals (seeded), " + std::to_string(runs) + " runs per goal and planner, time limit " + format_measured(time_limit) +
              " s per run (a failed run counts with the time it used), the planners in interleaved rounds (each once a round). Phase 1 is timed by ompl::tools::Benchmark (wall) and "
              "by the process's CPU time around each run (OMPL solves in a thread of its own; nothing else runs then): the "
              "verdict compares the CPU means of paired rounds by their ratio's 95 % interval (delta method, Student's t), two within 10 % of each other being a tie, and the steps by the "
              "interval of the ratio of the goals' mean steps; a statement is decided only when its interval lies on one side of the threshold. Phase 2 (Algorithm 4) "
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
