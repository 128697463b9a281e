// Claim walk-in-simulation (Figs. 5.8-5.11, 6.17: the thesis's motions executed in simulation and
// by HRP-2): random walks of the half-step generator, raw and smoothed (§4.2.2), run by the
// simulated robot of docs/simulation.md; beside them the thesis's form of the half-step (CoM
// velocity not zero at the half-steps' ends, §4.2.1) on the same steps; and the motions of the
// planning claims ch5-smoothing, ch5-stepping-over and ch6-online in their scenes
// (planning_motions.hpp).
#include <cstdio>

#include "planners/simulation/claims.hpp"
#include "planners/simulation/figures.hpp"
#include "planners/simulation/planning_motions.hpp"
#include "planners/simulation/verdict.hpp"
#include "planners/wpg/random_walk.hpp"
#include "planners/wpg/smoothing.hpp"
#include "support/csv.hpp"
#include "support/rng.hpp"

namespace footlab::planners::simulation {

namespace {

struct Variant {
  const char* name;
  wpg::BoundarySolve form;
  bool smoothed;
};
constexpr Variant kVariants[] = {{"at_rest_raw", wpg::BoundarySolve::at_rest, false},
                                 {"at_rest_smoothed", wpg::BoundarySolve::at_rest, true},
                                 {"thesis_raw", wpg::BoundarySolve::closed_form, false},
                                 {"thesis_smoothed", wpg::BoundarySolve::closed_form, true}};

PlannedMotion variant_motion(const robot::Robot& robot, const std::vector<wpg::Placement>& steps, const Variant& v) {
  wpg::Sequence seq = wpg::make_walk(robot, robot::Side::left, steps, v.form);
  if (v.smoothed) {
    const robot::SelfCollision collision(robot);
    wpg::smooth(robot, seq, wpg::kinematic_check(robot, collision));
  }
  return planned_motion(robot, wpg::sample(robot, seq, robot.gait.sample_dt));
}

support::Json run_variant(const robot::Robot& robot, const SimulationModel& model, const PlannedMotion& motion,
                          const std::vector<scene::Box>& boxes = {}) {
  const SimulationTrace trace = simulate(robot, model, motion, boxes);
  const SimulationVerdict v = judge(robot, trace);
  support::Json j = verdict_json(v, Thresholds{});
  j.erase("thresholds");
  j["duration_s"] = motion.duration();
  return j;
}

}  // namespace

support::Claim walk_in_simulation_claim() {
  support::Claim c;
  c.id = "walk-in-simulation";
  c.reference = "§4.2, §5.3.2, Figs. 5.8-5.11, 6.17";
  c.title = "planned walks executed by a simulated robot (DART)";
  c.thesis = "the planned motions, smoothed by the homotopy of §4.2.2, are executed in simulation and by HRP-2 "
             "without falling (Figs. 5.8-5.11, 6.17); no number given";
  c.run = [](const support::ClaimContext& ctx) {
    const robot::Robot& robot = robot::default_robot();
    const SimulationModel model = load_simulation_model(robot::default_robot_path());
    const std::size_t walks = ctx.quick() ? 2 : 20;
    const int transitions = ctx.quick() ? 3 : 8;
    const std::size_t variants = std::size(kVariants);
    std::vector<std::vector<wpg::Placement>> steps(walks);
    for (std::size_t w = 0; w < walks; ++w) {
      support::Rng rng(support::derive_seed(ctx.seed, w));
      steps[w] = wpg::random_steps(rng, robot::Side::left, transitions);
    }
    // The planning claims' motions, in their scenes, after the random walks.
    const std::vector<ScenarioMotion> scenarios = planning_claim_motions(ctx);
    const std::size_t random_runs = walks * variants;
    std::vector<support::Json> results =
        support::map_items<support::Json>(ctx, "walk-in-simulation", random_runs + scenarios.size(), [&](std::size_t i) {
          if (i >= random_runs) {
            const ScenarioMotion& sc = scenarios[i - random_runs];
            return run_variant(*sc.robot, model, sc.motion, sc.boxes);
          }
          return run_variant(robot, model, variant_motion(robot, steps[i / variants], kVariants[i % variants]));
        });
    const std::vector<support::Json> scenario_results(results.begin() + static_cast<std::ptrdiff_t>(random_runs), results.end());
    results.resize(random_runs);

    support::CsvTable csv({"walk", "variant", "duration_s", "passed", "fell", "slipped", "obstacle_contacts",
                           "max_slip_m", "max_cop_edge_time_s", "max_zmp_distance_m", "rms_zmp_distance_m",
                           "max_tracking_error_rad", "reason"});
    std::array<int, std::size(kVariants)> passed{};
    std::array<double, std::size(kVariants)> worst_zmp{};
    support::ClaimResult r;
    for (std::size_t i = 0; i < results.size(); ++i) {
      const support::Json& j = results[i];
      const std::size_t v = i % variants;
      passed[v] += j["passed"].get<bool>();
      worst_zmp[v] = std::max(worst_zmp[v], j["max_zmp_distance_m"].get<double>());
      const auto& reasons = j["reasons"];
      csv.add_row({static_cast<long long>(i / variants), std::string(kVariants[v].name), j["duration_s"].get<double>(),
                   static_cast<long long>(j["passed"].get<bool>()), static_cast<long long>(j["fell"].get<bool>()),
                   static_cast<long long>(j["slipped"].get<bool>()), j["obstacle_contacts"].get<long long>(),
                   j["max_slip_m"].get<double>(), j["max_cop_edge_time_s"].get<double>(),
                   j["max_zmp_distance_m"].get<double>(), j["rms_zmp_distance_m"].get<double>(),
                   j["max_tracking_error_rad"].get<double>(),
                   reasons.empty() ? std::string() : reasons[0].get<std::string>()});
      r.measured["walks"].push_back({{"walk", i / variants}, {"variant", kVariants[v].name}, {"result", j}});
    }
    csv.write(ctx.artifact("walk-in-simulation.csv"));
    // The planning claims' motions: per claim the share that passes and the worst ZMP distance.
    support::CsvTable plans_csv({"claim", "motion", "duration_s", "passed", "fell", "slipped", "obstacle_contacts",
                                 "max_slip_m", "max_cop_edge_time_s", "max_zmp_distance_m", "rms_zmp_distance_m", "reason"});
    struct ClaimShare {
      std::string claim;
      int passed = 0, motions = 0;
      double worst_zmp = 0;
    };
    std::vector<ClaimShare> shares = {{"ch5-smoothing"}, {"ch5-stepping-over"}, {"ch6-online"}};
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      const support::Json& j = scenario_results[i];
      for (ClaimShare& c : shares)
        if (c.claim == scenarios[i].claim) {
          c.passed += j["passed"].get<bool>(), ++c.motions;
          c.worst_zmp = std::max(c.worst_zmp, j["max_zmp_distance_m"].get<double>());
        }
      const auto& reasons = j["reasons"];
      plans_csv.add_row({scenarios[i].claim, scenarios[i].label, j["duration_s"].get<double>(),
                         static_cast<long long>(j["passed"].get<bool>()), static_cast<long long>(j["fell"].get<bool>()),
                         static_cast<long long>(j["slipped"].get<bool>()), j["obstacle_contacts"].get<long long>(),
                         j["max_slip_m"].get<double>(), j["max_cop_edge_time_s"].get<double>(),
                         j["max_zmp_distance_m"].get<double>(), j["rms_zmp_distance_m"].get<double>(),
                         reasons.empty() ? std::string() : reasons[0].get<std::string>()});
      r.measured["planning_motions"].push_back(
          {{"claim", scenarios[i].claim}, {"motion", scenarios[i].label}, {"result", j}});
    }
    plans_csv.write(ctx.artifact("walk-in-simulation-plans.csv"));
    // The ZMP and waist height of the first smoothed walk.
    const SimulationTrace first = simulate(robot, model, variant_motion(robot, steps[0], kVariants[1]), {});
    plot_simulation(first, robot, ctx.artifact("walk-in-simulation.png"));
    r.artifacts = {"walk-in-simulation.csv", "walk-in-simulation-plans.csv", "walk-in-simulation.png",
                   "walk-in-simulation_waist.png", "walk-in-simulation_tilt.png"};

    char line[400];
    auto share = [&](std::size_t v) {
      std::snprintf(line, sizeof line, "%d of %zu (worst |ZMP - planned| %.3f m)", passed[v], walks, worst_zmp[v]);
      return std::string(line);
    };
    r.comparisons = {{"random walks at rest, raw: ending standing, no slip, no contact", "all (executed)", share(0)},
                     {"the same smoothed (§4.2.2)", "all (executed)", share(1)},
                     {"thesis's form (CoM velocity not zero at the ends), raw", "-", share(2)},
                     {"thesis's form, smoothed", "-", share(3)}};
    for (const ClaimShare& c : shares) {
      if (c.motions > 0)
        std::snprintf(line, sizeof line, "%d of %d (worst |ZMP - planned| %.3f m)", c.passed, c.motions, c.worst_zmp);
      else
        std::snprintf(line, sizeof line, "%s", ctx.quick() && c.claim == "ch5-stepping-over" ? "not run at quick scale"
                                                                                              : "no plan found");
      r.comparisons.push_back({"motions of " + c.claim + " in their scenes: ending standing, no slip, no contact",
                               "all (executed)", line});
      r.measured[c.claim] = {{"passed", c.passed}, {"motions", c.motions}, {"worst_zmp_distance_m", c.worst_zmp}};
    }
    for (std::size_t v = 0; v < variants; ++v) {
      r.measured[kVariants[v].name] = {{"passed", passed[v]}, {"walks", walks}, {"worst_zmp_distance_m", worst_zmp[v]}};
    }
    int plan_passed = 0, plan_motions = 0;
    for (const ClaimShare& c : shares) plan_passed += c.passed, plan_motions += c.motions;
    std::snprintf(line, sizeof line,
                  "at rest: %d/%zu raw, %d/%zu smoothed walks pass; thesis's form: %d/%zu, %d/%zu; the planning claims' "
                  "motions: %d/%d",
                  passed[0], walks, passed[1], walks, passed[2], walks, passed[3], walks, plan_passed, plan_motions);
    r.ours = line;
    const bool all = passed[0] == static_cast<int>(walks) && passed[1] == static_cast<int>(walks) &&
                     plan_motions > 0 && plan_passed == plan_motions;
    r.verdict = all ? support::Verdict::reproduced : support::Verdict::deviates;
    if (!all) {
      for (std::size_t i = 0; i < results.size() && r.reason.empty(); ++i)
        if (i % variants < 2 && !results[i]["passed"].get<bool>())
          r.reason = std::string("walk ") + std::to_string(i / variants) + " (" + kVariants[i % variants].name +
                     ") fails in simulation: " + results[i]["reasons"][0].get<std::string>();
      for (std::size_t i = 0; i < scenarios.size() && r.reason.empty(); ++i)
        if (!scenario_results[i]["passed"].get<bool>())
          r.reason = scenarios[i].claim + " (" + scenarios[i].label + ") fails in simulation: " +
                     scenario_results[i]["reasons"][0].get<std::string>();
      if (r.reason.empty()) r.reason = "no motion of the planning claims (no plan found)";
    }
    r.details = "Each walk: " + std::to_string(transitions) +
                " random transitions of the half-step generator from a left support (wpg::random_steps), run by the "
                "simulated robot (DART 6.12, position-controlled joint servos at 1 kHz, Coulomb friction 0.7; "
                "docs/simulation.md). A walk "
                "passes when the robot neither falls (waist tilt > 20 deg or waist below 0.4 m) nor slips (a loaded sole "
                "moving > 5 mm), no centre of pressure stays at a sole's edge > 50 ms, and nothing but a sole touches "
                "the floor, through the motion and 1 s of the last posture held. The planning claims' motions are built "
                "by their code with their seeds (" + std::string(ctx.quick() ? "quick scale: the first plan on Setup 2 and "
                "the online claim's second goal" : "ch5-smoothing's plans, the first two on each stepping-over scene, "
                "the online claim's goals") +
                "), the smoothed motions in their scenes with the scenes' boxes as static bodies (the floor's holes "
                "are not modelled).";
    return r;
  };
  return c;
}

std::vector<support::Claim> claims() { return {walk_in_simulation_claim()}; }

}  // namespace footlab::planners::simulation
