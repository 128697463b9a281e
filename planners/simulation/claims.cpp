// Claim walk-in-simulation (Figs. 5.8-5.11, 6.17: the thesis's motions executed in simulation and
// by HRP-2): random walks of the half-step generator, raw and smoothed (§4.2.2), run by the
// simulated robot of docs/simulation.md; beside them the thesis's form of the half-step (CoM
// velocity not zero at the half-steps' ends, §4.2.1) on the same steps; and the motions of the
// planning claims ch5-smoothing, ch5-stepping-over and ch6-online in their scenes
// (planning_motions.hpp).
#include <algorithm>
#include <array>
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

// The two controllers each motion runs with: the stabilizer (the verdict's) and open loop.
constexpr bool kOpenLoop[] = {false, true};
const char* controller_name(bool open_loop) { return open_loop ? "open loop" : "stabilized"; }

support::Json run_variant(const robot::Robot& robot, const SimulationModel& model, const PlannedMotion& motion,
                          bool open_loop, const std::vector<scene::Box>& boxes = {}) {
  SimulationOptions options;
  options.open_loop = open_loop;
  const SimulationTrace trace = simulate(robot, model, motion, boxes, options);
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
    // Every motion twice, stabilized (item 2 m) and open loop (2 m + 1).
    const std::size_t random_runs = walks * variants, motions = random_runs + scenarios.size();
    const std::vector<support::Json> runs =
        support::map_items<support::Json>(ctx, "walk-in-simulation", 2 * motions, [&](std::size_t item) {
          const std::size_t i = item / 2;
          const bool open_loop = kOpenLoop[item % 2];
          if (i >= random_runs) {
            const ScenarioMotion& sc = scenarios[i - random_runs];
            return run_variant(*sc.robot, model, sc.motion, open_loop, sc.boxes);
          }
          return run_variant(robot, model, variant_motion(robot, steps[i / variants], kVariants[i % variants]), open_loop);
        });
    // [controller][motion]: 0 stabilized, 1 open loop.
    std::array<std::vector<support::Json>, 2> all;
    for (std::size_t item = 0; item < runs.size(); ++item) all[item % 2].push_back(runs[item]);

    // Per motion one row per controller; the shares per variant and claim, per controller.
    support::CsvTable csv({"walk", "variant", "controller", "duration_s", "passed", "fell", "slipped", "obstacle_contacts",
                           "max_slip_m", "max_cop_edge_time_s", "max_zmp_distance_m", "rms_zmp_distance_m",
                           "max_tracking_error_rad", "reason"});
    struct Share {
      int passed = 0, motions = 0;
      double worst_zmp = 0;
      void add(const support::Json& j) {
        passed += j["passed"].get<bool>(), ++motions;
        worst_zmp = std::max(worst_zmp, j["max_zmp_distance_m"].get<double>());
      }
    };
    auto first_reason = [](const support::Json& j) {
      return j["reasons"].empty() ? std::string() : j["reasons"][0].get<std::string>();
    };
    std::array<std::array<Share, std::size(kVariants)>, 2> variant_share{};
    support::ClaimResult r;
    for (std::size_t i = 0; i < random_runs; ++i) {
      const std::size_t v = i % variants;
      support::Json result;
      for (int c = 0; c < 2; ++c) {
        const support::Json& j = all[c][i];
        variant_share[c][v].add(j);
        csv.add_row({static_cast<long long>(i / variants), std::string(kVariants[v].name),
                     std::string(controller_name(kOpenLoop[c])), j["duration_s"].get<double>(),
                     static_cast<long long>(j["passed"].get<bool>()), static_cast<long long>(j["fell"].get<bool>()),
                     static_cast<long long>(j["slipped"].get<bool>()), j["obstacle_contacts"].get<long long>(),
                     j["max_slip_m"].get<double>(), j["max_cop_edge_time_s"].get<double>(),
                     j["max_zmp_distance_m"].get<double>(), j["rms_zmp_distance_m"].get<double>(),
                     j["max_tracking_error_rad"].get<double>(), first_reason(j)});
      }
      r.measured["walks"].push_back({{"walk", i / variants}, {"variant", kVariants[v].name},
                                     {"result", all[0][i]}, {"open_loop", all[1][i]}});
    }
    csv.write(ctx.artifact("walk-in-simulation.csv"));
    // The planning claims' motions: per claim the share that passes and the worst ZMP distance.
    support::CsvTable plans_csv({"claim", "motion", "controller", "duration_s", "passed", "fell", "slipped",
                                 "obstacle_contacts", "max_slip_m", "max_cop_edge_time_s", "max_zmp_distance_m",
                                 "rms_zmp_distance_m", "reason"});
    const std::vector<std::string> claim_ids = {"ch5-smoothing", "ch5-stepping-over", "ch6-online"};
    std::array<std::vector<Share>, 2> claim_share{std::vector<Share>(claim_ids.size()), std::vector<Share>(claim_ids.size())};
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      for (int c = 0; c < 2; ++c) {
        const support::Json& j = all[c][random_runs + i];
        for (std::size_t k = 0; k < claim_ids.size(); ++k)
          if (claim_ids[k] == scenarios[i].claim) claim_share[c][k].add(j);
        plans_csv.add_row({scenarios[i].claim, scenarios[i].label, std::string(controller_name(kOpenLoop[c])),
                           j["duration_s"].get<double>(), static_cast<long long>(j["passed"].get<bool>()),
                           static_cast<long long>(j["fell"].get<bool>()), static_cast<long long>(j["slipped"].get<bool>()),
                           j["obstacle_contacts"].get<long long>(), j["max_slip_m"].get<double>(),
                           j["max_cop_edge_time_s"].get<double>(), j["max_zmp_distance_m"].get<double>(),
                           j["rms_zmp_distance_m"].get<double>(), first_reason(j)});
      }
      r.measured["planning_motions"].push_back({{"claim", scenarios[i].claim}, {"motion", scenarios[i].label},
                                                {"result", all[0][random_runs + i]}, {"open_loop", all[1][random_runs + i]}});
    }
    plans_csv.write(ctx.artifact("walk-in-simulation-plans.csv"));
    // The ZMP of the first smoothed walk, stabilized and open loop.
    const PlannedMotion first = variant_motion(robot, steps[0], kVariants[1]);
    SimulationOptions open_loop;
    open_loop.open_loop = true;
    plot_simulation(simulate(robot, model, first, {}), robot, ctx.artifact("walk-in-simulation.png"));
    plot_simulation(simulate(robot, model, first, {}, open_loop), robot, ctx.artifact("walk-in-simulation-open-loop.png"));
    r.artifacts = {"walk-in-simulation.csv", "walk-in-simulation-plans.csv", "walk-in-simulation.png",
                   "walk-in-simulation_waist.png", "walk-in-simulation_tilt.png", "walk-in-simulation-open-loop.png",
                   "walk-in-simulation-open-loop_waist.png", "walk-in-simulation-open-loop_tilt.png"};

    char line[400];
    // "a of n stabilized (worst |ZMP - planned|); open loop b of n (...)"
    auto both = [&](const Share& stab, const Share& open) {
      std::snprintf(line, sizeof line, "%d of %d stabilized (worst |ZMP - planned| %.3f m); open loop %d of %d (%.3f m)",
                    stab.passed, stab.motions, stab.worst_zmp, open.passed, open.motions, open.worst_zmp);
      return std::string(line);
    };
    const char* variant_text[] = {"random walks at rest, raw: ending standing, no slip, no contact",
                                  "the same smoothed (§4.2.2)",
                                  "thesis's form (CoM velocity not zero at the ends), raw", "thesis's form, smoothed"};
    const char* variant_thesis[] = {"all (executed)", "all (executed)", "-", "-"};
    for (std::size_t v = 0; v < variants; ++v) {
      r.comparisons.push_back({variant_text[v], variant_thesis[v], both(variant_share[0][v], variant_share[1][v])});
      for (int c = 0; c < 2; ++c) {
        const Share& sh = variant_share[c][v];
        support::Json m = {{"passed", sh.passed}, {"walks", walks}, {"worst_zmp_distance_m", sh.worst_zmp}};
        if (c == 0) r.measured[kVariants[v].name] = m;
        else r.measured[kVariants[v].name]["open_loop"] = m;
      }
    }
    for (std::size_t k = 0; k < claim_ids.size(); ++k) {
      const Share& stab = claim_share[0][k];
      if (stab.motions > 0)
        both(stab, claim_share[1][k]);
      else
        std::snprintf(line, sizeof line, "%s", ctx.quick() && claim_ids[k] == "ch5-stepping-over" ? "not run at quick scale"
                                                                                                   : "no plan found");
      r.comparisons.push_back({"motions of " + claim_ids[k] + " in their scenes: ending standing, no slip, no contact",
                               "all (executed)", line});
      r.measured[claim_ids[k]] = {{"passed", stab.passed}, {"motions", stab.motions}, {"worst_zmp_distance_m", stab.worst_zmp},
                                  {"open_loop", {{"passed", claim_share[1][k].passed},
                                                 {"worst_zmp_distance_m", claim_share[1][k].worst_zmp}}}};
    }
    std::array<int, 2> plan_passed{}, plan_motions{};
    for (int c = 0; c < 2; ++c)
      for (const Share& sh : claim_share[c]) plan_passed[c] += sh.passed, plan_motions[c] += sh.motions;
    const auto& st = variant_share[0];
    const auto& ol = variant_share[1];
    std::snprintf(line, sizeof line,
                  "stabilized: at rest %d/%zu raw, %d/%zu smoothed walks pass; thesis's form %d/%zu, %d/%zu; the planning "
                  "claims' motions %d/%d (open loop: %d, %d; %d, %d; %d)",
                  st[0].passed, walks, st[1].passed, walks, st[2].passed, walks, st[3].passed, walks, plan_passed[0],
                  plan_motions[0], ol[0].passed, ol[1].passed, ol[2].passed, ol[3].passed, plan_passed[1]);
    r.ours = line;
    // The verdict is the stabilized robot's (HRP-2 walks with its stabilizer).
    const bool every = st[0].passed == static_cast<int>(walks) && st[1].passed == static_cast<int>(walks) &&
                       plan_motions[0] > 0 && plan_passed[0] == plan_motions[0];
    r.verdict = every ? support::Verdict::reproduced : support::Verdict::deviates;
    if (!every) {
      for (std::size_t i = 0; i < random_runs && r.reason.empty(); ++i)
        if (i % variants < 2 && !all[0][i]["passed"].get<bool>())
          r.reason = std::string("walk ") + std::to_string(i / variants) + " (" + kVariants[i % variants].name +
                     ") fails in simulation, stabilized: " + first_reason(all[0][i]);
      for (std::size_t i = 0; i < scenarios.size() && r.reason.empty(); ++i)
        if (!all[0][random_runs + i]["passed"].get<bool>())
          r.reason = scenarios[i].claim + " (" + scenarios[i].label + ") fails in simulation, stabilized: " +
                     first_reason(all[0][random_runs + i]);
      if (r.reason.empty()) r.reason = "no motion of the planning claims (no plan found)";
    }
    r.details = "Each walk: " + std::to_string(transitions) +
                " random transitions of the half-step generator from a left support (wpg::random_steps), run by the "
                "simulated robot (DART 6.12, position-controlled joint servos at 1 kHz, Coulomb friction 0.7; "
                "docs/simulation.md), with the stabilizer (ankle damping control on the soles' forces) and open loop "
                "(the planned joint angles alone); the verdict is the stabilized robot's. A walk "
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
