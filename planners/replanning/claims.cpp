// Claim ch5-replanning (§5.4, Fig. 5.11): while the robot walks, boxes are moved or appear in
// front of it; the planner repairs the motion, and "the robot can typically replan the
// trajectory only 1 or 2 steps after the current one". Measured on the Fig. 5.11-like scene
// (examples/replan-bar.json: a bar 5 cm above the floor moved across the path) and on random
// scenarios (random_scenarios.hpp), in the simulated clock: the goal reached, the collisions of
// the executed samples with the boxes as they were then (collision_audit.hpp, independent of the
// planner's checks), and the latency in steps of every repair.
#include "planners/replanning/claims.hpp"

#include <algorithm>
#include <map>

#include "planners/discrete/swept_volume.hpp"
#include "planners/replanning/collision_audit.hpp"
#include "planners/replanning/run_summary.hpp"
#include "planners/replanning/random_scenarios.hpp"
#include "planners/replanning/run_files.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/files.hpp"
#include "support/median.hpp"
#include "support/rng.hpp"
#include "support/text.hpp"

namespace footlab::planners::replanning {

namespace {

using support::median;

std::string percent(double fraction) { return support::format_measured(100 * fraction) + " %"; }

support::ClaimResult run(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const discrete::TransitionModel model(discrete::default_transition_model(robot, ctx.jobs), robot.gait.via_z);
  const Scenario bar = read_scenario(scene::example_path("replan-bar.json"), robot);
  const discrete::SimpleSetup base(robot, bar.scene, model, discrete::LowerLegModel::direct(robot, model, ctx.jobs),
                                   bar.settings.point_spacing, ctx.jobs);
  const std::size_t count = ctx.quick() ? 10 : 50;
  // Scenario i is run with seed[i], the seed that placed its events on the first plan (the
  // runs's first plan is then the same).
  std::vector<Scenario> scenarios{bar};
  std::vector<std::uint64_t> seeds{support::derive_seed(ctx.seed, count)};
  for (std::size_t i = 0; i < count; ++i) {
    seeds.push_back(support::derive_seed(ctx.seed, i));
    scenarios.push_back(random_scenario(base, seeds.back()));
  }

  // The Fig. 5.11-like run whole (its figures need the motion), then the random runs as
  // summaries, shared with the other copies of the run under mpirun (run_summary.hpp). One
  // thread each: the trials share the transition model's sweeps (read-only) and the planners'
  // own objects are made per query, so the results do not depend on the thread count either way.
  support::ClaimContext serial = ctx;
  serial.jobs = 1;
  auto run_one = [&](std::size_t i) {
    RunOptions options;
    options.seed = seeds[i];
    return run_scenario(scenarios[i], base, options);
  };
  const Run bar_run = run_one(0);
  std::vector<RunSummary> runs{summarize(bar_run, audit_collisions(robot, bar, bar_run).size())};
  const std::vector<RunSummary> random_runs =
      support::map_items<RunSummary>(serial, "replanning runs", count, [&](std::size_t k) {
        const Run r = run_one(k + 1);
        return summarize(r, audit_collisions(robot, scenarios[k + 1], r).size());
      });
  runs.insert(runs.end(), random_runs.begin(), random_runs.end());

  support::CsvTable events({"scenario", "t", "kind", "detected_t", "ready_t", "steps_after_current", "repair",
                            "first_step", "replaced_steps", "new_steps", "planner_charged_s", "planner_wall_s"});
  support::CsvTable table({"scenario", "planned", "reached_goal", "steps", "duration_s", "events", "repairs",
                           "collisions"});
  std::map<std::size_t, std::size_t> latency;  // steps after the current one -> repairs
  std::size_t repairs = 0, next_step = 0, within_two = 0, reached = 0, planned = 0, collisions = 0, late = 0, stops = 0;
  std::vector<double> reaction_s, wall_s;
  const CostModel cost;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSummary& r = runs[i];
    const std::string name = i == 0 ? "bar (Fig. 5.11)" : scenarios[i].scene.name;
    std::size_t run_repairs = 0;
    for (const EventRecord& e : r.events) {
      auto opt = [](const std::optional<double>& v) { return v ? support::CsvTable::Cell{*v} : support::CsvTable::Cell{""}; };
      events.add_row({name, e.t, to_string(e.kind), opt(e.detected_t), opt(e.ready_t),
                      e.steps_after_current ? support::CsvTable::Cell{static_cast<long long>(*e.steps_after_current)}
                                            : support::CsvTable::Cell{""},
                      e.repair, static_cast<long long>(e.first_step), static_cast<long long>(e.replaced_steps),
                      static_cast<long long>(e.new_steps), cost.seconds(e.work), e.work.wall_s});
      if (!e.detected_t) continue;
      if (!e.ready_t) {
        ++late;
        continue;
      }
      ++repairs, ++run_repairs;
      stops += e.repair == "stop";
      const std::size_t k = e.steps_after_current.value_or(0);
      ++latency[k];
      next_step += k == 1;
      within_two += k >= 1 && k <= 2;
      reaction_s.push_back(*e.ready_t - e.t);
      wall_s.push_back(e.work.wall_s);
    }
    planned += r.planned;
    reached += r.reached_goal;
    collisions += r.collisions;
    table.add_row({name, static_cast<long long>(r.planned), static_cast<long long>(r.reached_goal),
                   static_cast<long long>(r.steps), r.duration_s,
                   static_cast<long long>(r.events.size()), static_cast<long long>(run_repairs),
                   static_cast<long long>(r.collisions)});
  }
  events.write(ctx.artifact("events.csv"));
  // Every scenario as a SCENARIO.json, to replay one with `footlab replan`.
  std::filesystem::create_directories(ctx.artifact("scenarios"));
  for (std::size_t i = 1; i < scenarios.size(); ++i)
    support::write_file_atomic(ctx.artifact("scenarios") / ("random-" + std::to_string(i) + ".json"),
                               scenario_to_json(scenarios[i]).dump(1) + "\n");
  table.write(ctx.artifact("runs.csv"));
  write_run_svg(ctx.artifact("bar.svg"), robot, bar_run, bar);
  // The 3D view of the bar run (bar-walk.html, its still bar-walk.png), linked from bar.html.
  const std::vector<std::string> bar_view = view::walk_view_artifacts(
      ctx, "bar-walk", robot, view::motion_of(robot, bar_run.executed, bar.scene.start), run_walk_view(bar_run, bar));
  write_run_html(ctx.artifact("bar.html"), robot, bar_run, bar, "bar-walk.html");
  support::BarChart chart;
  chart.title = "repairs by steps after the current one";
  chart.y_label = "repairs";
  support::BarChart::Group g{"ours", {}};
  for (const auto& [k, n] : latency) chart.categories.push_back(std::to_string(k)), g.values.push_back(double(n));
  chart.groups.push_back(g);
  if (!latency.empty()) chart.save(ctx.artifact("latency.svg"));

  const double next_fraction = repairs ? double(next_step) / repairs : 0;
  const double two_fraction = repairs ? double(within_two) / repairs : 0;
  support::ClaimResult r;
  r.measured = {{"scenarios", runs.size()},        {"planned", planned},
                {"reached_goal", reached},         {"collisions", collisions},
                {"repairs", repairs},              {"late_repairs", late},
                {"stops", stops},                  {"next_step_fraction", next_fraction},
                {"within_two_fraction", two_fraction}, {"median_reaction_s", median(reaction_s)},
                {"median_planner_wall_s", median(wall_s)}, {"bar_reached_goal", runs[0].reached_goal},
                {"bar_repair", runs[0].events.empty() ? "" : runs[0].events[0].repair}};
  support::Json hist = support::Json::object();
  for (const auto& [k, n] : latency) hist[std::to_string(k)] = n;
  r.measured["latency_steps"] = hist;
  const std::string fig = runs[0].reached_goal ? "reached" : "not reached";
  r.comparisons = {
      {"Fig. 5.11: bar moved across the path while walking", "the robot replans and goes on",
       runs[0].events.empty() ? "-" : runs[0].events[0].repair + " repair, goal " + fig},
      {"repairs on the very next step", "typically 1 or 2 steps after the current one (our target: >= 95 %)",
       percent(next_fraction) + " of " + std::to_string(repairs)},
      {"repairs 1 or 2 steps after the current one", "typical", percent(two_fraction)},
      {"collisions of executed samples (audit)", "0 (the robot walks safely)", std::to_string(collisions)},
      {"runs reaching the goal", "-", std::to_string(reached) + " of " + std::to_string(runs.size())},
      {"median event -> repaired motion in the buffer (simulated)", "-", support::format_measured(median(reaction_s)) + " s"},
      {"median planner wall time per event", "-", support::format_measured(median(wall_s)) + " s"}};
  r.ours = percent(next_fraction) + " of " + std::to_string(repairs) + " repairs on the next step, " +
           std::to_string(collisions) + " collisions, " + std::to_string(reached) + "/" + std::to_string(runs.size()) +
           " reach the goal";
  r.artifacts = {"runs.csv", "events.csv", "bar.svg"};
  r.artifacts.insert(r.artifacts.end(), bar_view.begin(), bar_view.end());
  if (!latency.empty()) r.artifacts.push_back("latency.svg");
  r.details = "Simulated clock: a planner job takes the time charged by the cost model (" +
              support::format_measured(cost.per_check_s * 1e6) + " us per transition check, " +
              support::format_measured(cost.per_sample_s * 1e6) + " us per sample of the real-body check, " +
              support::format_measured(cost.per_setup_s * 1e3) +
              " ms per scene prepared). The runs use the RRT variant for the repairs; the bar of 5 cm is walked around "
              "(our gait does not step over it, docs/discrete.md). bar.html replays the Fig. 5.11-like run.";
  if (collisions > 0) {
    r.verdict = support::Verdict::failed;
    r.reason = std::to_string(collisions) + " executed samples meet a box (audit)";
  } else if (repairs == 0) {
    r.verdict = support::Verdict::failed;
    r.reason = "no event needed a repair: the scenarios test nothing";
  } else if (next_fraction >= 0.95) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = "only " + percent(next_fraction) + " of the repairs take over on the next step (goal 95 %), " +
               percent(two_fraction) + " within 2 steps; " + std::to_string(late) + " came too late";
  }
  return r;
}

}  // namespace

std::vector<support::Claim> claims() {
  return {{"ch5-replanning", "§5.4, Fig. 5.11", "replanning while walking (simulation)",
           "boxes moved while the robot walks are avoided; the robot can typically replan the trajectory only 1 or 2 "
           "steps after the current one",
           run}};
}

}  // namespace footlab::planners::replanning
