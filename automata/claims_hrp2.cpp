// Claim hrp2-as-2cm (automata/claims_hrp2.hpp): HRP-2's transition model as a 2-counter machine.
#include "automata/claims_hrp2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "automata/hrp2_figure.hpp"
#include "automata/lattice_astar.hpp"
#include "automata/reach.hpp"
#include "automata/stepping_model.hpp"
#include "automata/stepping_replay.hpp"
#include "automata/universal.hpp"
#include "automata/universal_obstruction.hpp"
#include "automata/uturn.hpp"
#include "automata/witness_check.hpp"
#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/median.hpp"
#include "support/rng.hpp"
#include "support/text.hpp"

namespace footlab::automata {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

constexpr double kGoalRadius = 1.5;  // m: goals drawn in this disk around the start
constexpr std::uint64_t kAstarExpansions = 3'000'000;
constexpr std::uint64_t kExplicitLimit = 1'000'000;

// One resolution: the machine, Def. 2.2.4, App. A.
struct Resolution {
  double rho = 0;
  std::size_t states = 0, transitions = 0, merged = 0;
  double max_snapping_error = 0, convert_s = 0;
  bool uturn = false;
  std::string uturn_reason;
  std::size_t uturn_witnesses = 0, uturn_replayed = 0;
  double uturn_s = 0;
  bool universal = false;
  std::string universal_reason, failed_step;
  double universal_s = 0;
  std::size_t universal_witnesses = 0, universal_replayed = 0;
  double witness_s = 0;
  std::vector<UnreachableConfiguration> unreachable;
  std::size_t unreachable_certified = 0;
};

// One goal of the free-floor comparison at one resolution.
struct Goal {
  Configuration target;
  bool engine_reachable = false, engine_unknown = false, engine_replayed = false, engine_footsteps = false;
  bool engine_certified = false;  // unreachable with a replayed certificate
  std::string engine_method;
  double engine_s = 0;
  std::string engine_length;  // expanded length of the compressed witness
  double engine_drift = 0;
  bool astar_found = false, astar_exhausted = false, astar_replayed = false, astar_footsteps = false;
  std::size_t astar_steps = 0;
  std::uint64_t astar_expanded = 0;
  double astar_s = 0, astar_drift = 0, astar_step_error = 0;
  FloorPlan planner;
  std::string error;
};

// Configurations drawn uniformly: a state, a grid point in the disk of radius kGoalRadius.
std::vector<Configuration> random_goals(const Machine& m, double rho, std::size_t n, std::uint64_t seed) {
  support::Rng rng(seed);
  std::vector<Configuration> out;
  const std::int64_t r = static_cast<std::int64_t>(std::floor(kGoalRadius / rho));
  while (out.size() < n) {
    const std::int64_t x = rng.between(-r, r), y = rng.between(-r, r);
    if (x * x + y * y > r * r) continue;
    out.push_back(Configuration{static_cast<StateId>(rng.below(m.state_count())), x, y});
  }
  return out;
}

Resolution decide_resolution(const SteppingMachine& sm, double convert_s, std::uint64_t seed) {
  const Machine& m = sm.machine;
  Resolution r;
  r.rho = sm.resolution;
  r.states = m.state_count();
  r.transitions = m.transition_count();
  r.merged = sm.merged;
  r.max_snapping_error = sm.max_snapping_error;
  r.convert_s = convert_s;
  // Def. 2.2.4 with the half turn about the support foot (stepping.hpp): conditions 1-2 exactly,
  // condition 3 by the engine, each U-turn path replayed again here.
  auto t0 = std::chrono::steady_clock::now();
  const UturnReport u = check_uturn(m, m.uturn);
  r.uturn_s = seconds_since(t0);
  r.uturn = u.uturn;
  r.uturn_reason = m.uturn ? u.reason : "the half turn does not map states to states";
  for (StateId q = 0; q < u.witnesses.size(); ++q) {
    if (!u.witnesses[q]) continue;
    ++r.uturn_witnesses;
    r.uturn_replayed += check_witness(m, {q, 0, 0}, {(*m.uturn)[q], 0, 0}, *u.witnesses[q]).ok;
  }
  // Thm 2.2.2 / App. A from the start L@0.
  t0 = std::chrono::steady_clock::now();
  const UniversalResult ur = decide_universal(m, 0);
  r.universal_s = seconds_since(t0);
  r.universal = ur.universal;
  r.universal_reason = ur.reason;
  r.failed_step = to_string(ur.failed_step);
  if (ur.universal && u.uturn) {
    // Witnesses for random targets: near ones on the floor and far ones (64-bit counters).
    t0 = std::chrono::steady_clock::now();
    UturnPaths paths(m, *m.uturn);
    support::Rng rng(seed);
    for (int i = 0; i < 8; ++i) {
      Configuration target{static_cast<StateId>(rng.below(m.state_count())), 0, 0};
      if (i < 4) {
        target.x = rng.between(-300, 300);
        target.y = rng.between(-300, 300);
      } else {
        target.x = BigInt(std::to_string(rng.next())) - BigInt(std::to_string(rng.next()));
        target.y = BigInt(std::to_string(rng.next())) - BigInt(std::to_string(rng.next()));
      }
      ++r.universal_witnesses;
      r.universal_replayed += check_witness(m, {0, 0, 0}, target, universal_witness(m, ur, paths, target)).ok;
    }
    r.witness_s = seconds_since(t0);
  } else if (!ur.universal) {
    r.unreachable = unreachable_examples(m, ur);
    for (const UnreachableConfiguration& c : r.unreachable) r.unreachable_certified += c.certified;
  }
  return r;
}

Goal compare_goal(const SteppingCapabilities& caps, const SteppingMachine& sm, const Configuration& target) {
  const Machine& m = sm.machine;
  const Configuration source{0, 0, 0};
  Goal g;
  g.target = target;
  try {
    auto t0 = std::chrono::steady_clock::now();
    ReachQuery q{&m, source, target};
    const ReachResult res = reach(q);
    g.engine_s = seconds_since(t0);
    g.engine_reachable = res.reachable;
    g.engine_unknown = res.unknown;
    g.engine_method = res.stats.method;
    if (res.witness) {
      g.engine_replayed = check_witness(m, source, target, *res.witness).ok;
      g.engine_length = res.witness->expanded_length().get_str();
      const FootstepReplay fr =
          replay_footsteps(caps, sm, source, target, expand(*res.witness, kExplicitLimit, "engine witness"));
      g.engine_footsteps = fr.ok;
      g.engine_drift = fr.drift;
      if (!fr.ok) g.error = "engine footsteps: " + fr.failure;
    }
    if (res.certificate) g.engine_certified = check_unreachability(m, source, target, *res.certificate).ok;
    t0 = std::chrono::steady_clock::now();
    const LatticeAstarResult a = lattice_astar(m, source, target, kAstarExpansions);
    g.astar_s = seconds_since(t0);
    g.astar_found = a.found;
    g.astar_exhausted = a.exhausted;
    g.astar_expanded = a.expanded;
    if (a.found) {
      g.astar_steps = a.walk.size();
      g.astar_replayed = check_witness(m, source, target, witness_of_walk(a.walk)).ok;
      const FootstepReplay fr = replay_footsteps(caps, sm, source, target, a.walk);
      g.astar_footsteps = fr.ok;
      g.astar_drift = fr.drift;
      g.astar_step_error = fr.max_step_error;
      if (!fr.ok && g.error.empty()) g.error = "A* footsteps: " + fr.failure;
    }
  } catch (const std::exception& e) {
    g.error = e.what();
  }
  return g;
}

using support::median;

std::string cm(double metres) { return support::format_measured(100 * metres) + " cm"; }

support::ClaimResult run(const Hrp2Sources& sources, const support::ClaimContext& ctx) {
  auto t0 = std::chrono::steady_clock::now();
  const support::Json model = sources.model(ctx);
  const double model_s = seconds_since(t0);
  support::write_file_atomic(ctx.artifact("MODEL.json"), model.dump(1) + "\n");
  const SteppingCapabilities caps = stepping_from_model_json(support::JsonField(model, "MODEL.json"), std::nullopt);
  const std::vector<double> resolutions{0.05, 0.025, 0.01};
  const std::size_t goals_per_resolution = ctx.quick() ? 40 : 300;

  support::CsvTable sizes({"rho_m", "states", "transitions", "merged", "max_snapping_error_m", "bound_m", "convert_s",
                           "uturn", "uturn_paths_replayed", "uturn_s", "universal", "failed_step", "universal_s",
                           "universal_witnesses_replayed", "witnesses_s", "unreachable_certified"});
  support::CsvTable goals_csv({"rho_m", "goal", "state", "x", "y", "engine", "engine_method", "engine_s",
                               "engine_expanded_length", "engine_replayed", "engine_footsteps", "engine_drift_m",
                               "astar", "astar_steps", "astar_expanded", "astar_s", "astar_replayed", "astar_footsteps",
                               "astar_drift_m", "planner_found", "planner_status", "planner_steps", "planner_s",
                               "planner_end_error_m", "error"});
  std::vector<Resolution> decided;
  std::size_t total_goals = 0, agree = 0, exhausted = 0, engine_ok = 0, astar_ok = 0, planner_found = 0;
  std::size_t planner_fewer = 0, planner_more = 0, planner_equal = 0;
  std::string first_error;
  support::Json by_resolution = support::Json::array();
  std::vector<support::Comparison> rows;
  bool rounding_ok = true;
  for (std::size_t ri = 0; ri < resolutions.size(); ++ri) {
    const double rho = resolutions[ri];
    t0 = std::chrono::steady_clock::now();
    const SteppingMachine sm = stepping_to_machine(caps, rho);
    const double convert_s = seconds_since(t0);
    rounding_ok = rounding_ok && sm.max_snapping_error <= rho * std::sqrt(0.5) + 1e-12;
    Resolution r = decide_resolution(sm, convert_s, support::derive_seed(ctx.seed, 1000 + ri));
    // The free floor: the exact engine against A* on the same lattice, one goal per item.
    const std::vector<Configuration> targets =
        random_goals(sm.machine, rho, goals_per_resolution, support::derive_seed(ctx.seed, 2000 + ri));
    std::vector<Goal> goals(targets.size());
    support::for_each_item(ctx, "hrp2-as-2cm goals at " + cm(rho), targets.size(),
                           [&](std::size_t i) { goals[i] = compare_goal(caps, sm, targets[i]); });
    // The planners' A* on the real transitions, to a disk of radius rho / sqrt 2 about each goal.
    std::vector<FloorQuery> queries;
    for (const Configuration& c : targets) queries.push_back({c.x.get_d() * rho, c.y.get_d() * rho, rho * std::sqrt(0.5)});
    const std::vector<FloorPlan> plans = sources.plan(ctx, model, queries);
    ensure(plans.size() == queries.size(), "hrp2-as-2cm: one plan per query expected");
    std::vector<double> engine_s, astar_s, planner_s, astar_steps, drift_per_step;
    std::size_t res_agree = 0, res_planner_found = 0;
    double max_drift = 0;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      Goal& g = goals[i];
      g.planner = plans[i];
      ++total_goals;
      const bool answered = !g.engine_unknown && !g.astar_exhausted;
      const bool same = answered && g.engine_reachable == g.astar_found;
      agree += same;
      res_agree += same;
      exhausted += g.astar_exhausted;
      engine_ok += g.engine_reachable ? (g.engine_replayed && g.engine_footsteps) : g.engine_certified;
      astar_ok += !g.astar_found || (g.astar_replayed && g.astar_footsteps);
      planner_found += g.planner.found;
      res_planner_found += g.planner.found;
      if (g.planner.found && g.astar_found) {
        planner_fewer += g.planner.steps < g.astar_steps;
        planner_more += g.planner.steps > g.astar_steps;
        planner_equal += g.planner.steps == g.astar_steps;
      }
      if (first_error.empty() && !g.error.empty()) first_error = g.error;
      engine_s.push_back(g.engine_s);
      astar_s.push_back(g.astar_s);
      planner_s.push_back(g.planner.seconds);
      if (g.astar_found) {
        astar_steps.push_back(static_cast<double>(g.astar_steps));
        max_drift = std::max(max_drift, g.astar_drift);
        if (g.astar_steps > 0) drift_per_step.push_back(g.astar_drift / static_cast<double>(g.astar_steps));
      }
      const double end_error = std::hypot(g.planner.end_x - g.target.x.get_d() * rho, g.planner.end_y - g.target.y.get_d() * rho);
      goals_csv.add_row({rho, static_cast<long long>(i), sm.machine.state_name(g.target.state), g.target.x.get_str(),
                         g.target.y.get_str(),
                         g.engine_unknown ? "unknown" : g.engine_reachable ? "reachable" : "unreachable", g.engine_method,
                         g.engine_s, g.engine_length, g.engine_replayed ? "true" : "false",
                         g.engine_footsteps ? "true" : "false", g.engine_drift,
                         g.astar_exhausted ? "exhausted" : g.astar_found ? "found" : "none",
                         static_cast<long long>(g.astar_steps), static_cast<long long>(g.astar_expanded), g.astar_s,
                         g.astar_replayed ? "true" : "false", g.astar_footsteps ? "true" : "false", g.astar_drift,
                         g.planner.found ? "true" : "false", g.planner.status, static_cast<long long>(g.planner.steps),
                         g.planner.seconds, g.planner.found ? end_error : -1.0, g.error});
    }
    sizes.add_row({rho, static_cast<long long>(r.states), static_cast<long long>(r.transitions),
                   static_cast<long long>(r.merged), r.max_snapping_error, rho * std::sqrt(0.5), r.convert_s,
                   r.uturn ? "true" : "false",
                   std::to_string(r.uturn_replayed) + "/" + std::to_string(r.uturn_witnesses), r.uturn_s,
                   r.universal ? "true" : "false", r.failed_step, r.universal_s,
                   std::to_string(r.universal_replayed) + "/" + std::to_string(r.universal_witnesses), r.witness_s,
                   std::to_string(r.unreachable_certified) + "/" + std::to_string(r.unreachable.size())});
    support::Json unreachable = support::Json::array();
    for (const UnreachableConfiguration& c : r.unreachable)
      unreachable.push_back({{"configuration", format_configuration(sm.machine, c.target)},
                             {"why", c.why},
                             {"certified", c.certified}});
    by_resolution.push_back({{"rho_m", rho},
                             {"states", r.states},
                             {"transitions", r.transitions},
                             {"merged", r.merged},
                             {"max_snapping_error_m", r.max_snapping_error},
                             {"convert_s", r.convert_s},
                             {"uturn", r.uturn},
                             {"uturn_reason", r.uturn_reason},
                             {"uturn_paths", r.uturn_witnesses},
                             {"uturn_paths_replayed", r.uturn_replayed},
                             {"uturn_s", r.uturn_s},
                             {"universal", r.universal},
                             {"universal_reason", r.universal_reason},
                             {"universal_s", r.universal_s},
                             {"universal_witnesses", r.universal_witnesses},
                             {"universal_witnesses_replayed", r.universal_replayed},
                             {"unreachable", unreachable},
                             {"goals", goals.size()},
                             {"engine_astar_agree", res_agree},
                             {"astar_median_steps", median(astar_steps)},
                             {"astar_max_drift_m", max_drift},
                             {"astar_max_drift_per_step_m",
                              drift_per_step.empty() ? 0 : *std::max_element(drift_per_step.begin(), drift_per_step.end())},
                             {"engine_median_s", median(engine_s)},
                             {"astar_median_s", median(astar_s)},
                             {"planner_found", res_planner_found},
                             {"planner_median_s", median(planner_s)}});
    const std::string size = std::to_string(r.states) + " states, " + std::to_string(r.transitions) + " transitions";
    rows.push_back({"machine at rho = " + cm(rho) + " (conversion time)", "finite (§2.1)",
                    size + " (" + support::format_measured(r.convert_s) + " s); largest rounding " +
                        cm(r.max_snapping_error) + " <= rho/sqrt 2 = " + cm(rho * std::sqrt(0.5))});
    rows.push_back({"U-turn property at " + cm(rho) + " (time)", "natural for bipeds (§2.2.2)",
                    std::string(r.uturn ? "holds" : "fails") + ", " + std::to_string(r.uturn_replayed) + "/" +
                        std::to_string(r.uturn_witnesses) + " U-turn paths replay (" +
                        support::format_measured(r.uturn_s) + " s)"});
    rows.push_back({"universal reachability from L@0 at " + cm(rho) + " (time)", "linear time (Thm 2.2.2)",
                    std::string(r.universal ? "holds" : "fails: " + r.universal_reason) + " (" +
                        support::format_measured(r.universal_s) + " s); " +
                        (r.universal ? std::to_string(r.universal_replayed) + "/" +
                                           std::to_string(r.universal_witnesses) + " witnesses replay"
                                     : std::to_string(r.unreachable_certified) + "/" +
                                           std::to_string(r.unreachable.size()) + " unreachable configurations certified")});
    rows.push_back({"free floor at " + cm(rho) + ": engine vs lattice A*", "-",
                    std::to_string(res_agree) + "/" + std::to_string(goals.size()) + " agree; A* median " +
                        support::format_measured(median(astar_steps)) + " steps, real steps drift up to " +
                        cm(max_drift) + "; planners' A* reaches " + std::to_string(res_planner_found) + "/" +
                        std::to_string(goals.size()) + " disks of radius " + cm(rho * std::sqrt(0.5))});
    decided.push_back(std::move(r));
    if (ri == 1) {
      // The reachable set from the start after a few steps, on the 2.5 cm machine.
      const ReachableFigure fig = draw_reachable_set(caps, sm, 3, ctx.artifact("reachable.png"));
      support::Json counts = support::Json::array();
      for (std::size_t k = 0; k < fig.configurations.size(); ++k)
        counts.push_back({{"steps", k}, {"configurations", fig.configurations[k]}, {"cells", fig.cells[k]}});
      by_resolution.back()["reachable_by_steps"] = counts;
    }
  }
  sizes.write(ctx.artifact("machines.csv"));
  goals_csv.write(ctx.artifact("goals.csv"));

  support::ClaimResult res;
  res.artifacts = {"machines.csv", "goals.csv", "reachable.png", "MODEL.json"};
  std::size_t uturn_all = 0, universal_all = 0, replays_ok = 0, replays = 0;
  for (const Resolution& r : decided) {
    uturn_all += r.uturn;
    universal_all += r.universal;
    replays += r.uturn_witnesses + r.universal_witnesses + r.unreachable.size();
    replays_ok += r.uturn_replayed + r.universal_replayed + r.unreachable_certified;
  }
  res.measured = {{"model_rows", caps.sequences.size()}, {"model_s", model_s},   {"resolutions", by_resolution},
                  {"goals", total_goals},                {"agree", agree},       {"astar_exhausted", exhausted},
                  {"engine_certified", engine_ok},       {"astar_replayed", astar_ok},
                  {"planner_found", planner_found},      {"planner_fewer_steps", planner_fewer},
                  {"planner_more_steps", planner_more},  {"planner_equal_steps", planner_equal},
                  {"certificates", replays},             {"certificates_replayed", replays_ok}};
  res.comparisons = rows;
  res.comparisons.push_back({"planners' A* (real transitions, disk goal) vs lattice A* (exact configuration)", "-",
                             "fewer steps " + std::to_string(planner_fewer) + ", equal " + std::to_string(planner_equal) +
                                 ", more " + std::to_string(planner_more) + " (where both found)"});
  res.ours = "U-turn " + std::to_string(uturn_all) + "/3, universal " + std::to_string(universal_all) + "/3 resolutions; " +
             std::to_string(agree) + "/" + std::to_string(total_goals) + " goals: engine = lattice A*; " +
             std::to_string(replays_ok) + "/" + std::to_string(replays) + " certificates replay";
  res.details =
      "MODEL.json of wpg transitions (the default robot, " + std::to_string(caps.sequences.size()) +
      " rows: left then right support) converted as in §2.1: states (support foot, absolute orientation of the support "
      "foot), one transition per row and state, its displacement rotated into the world frame and rounded to the grid "
      "of resolution rho (nearest point, per transition). The half turn (side, theta) -> (side, theta + 180 deg) is "
      "checked as the involution of Def. 2.2.4 (conditions 1-2 exactly, condition 3 by the engine, each U-turn path "
      "replayed), then App. A decides universal reachability from L@0 (left support at the origin facing x); a "
      "universal machine gives witnesses for random targets (near, and with 64-bit counters), replayed; a machine that "
      "is not gives unreachable configurations with certificates. On the free floor, " +
      std::to_string(goals_per_resolution) +
      " random configurations per resolution (a state, a grid point within 1.5 m) are asked to the exact engine "
      "(witness replayed by the checker and again as footsteps: each step within rho/sqrt 2 of the robot's, turning by "
      "its angle) and to A* on the same lattice (cost 1 per step, exact admissible heuristic, at most 3*10^6 "
      "expansions); the planners' A* (planners/discrete, real transitions, empty floor, at most 10^4 (quick) or "
      "2*10^4 (full) expansions) is asked for a disk of radius rho/sqrt 2 about the same point, whatever the foot and "
      "orientation. Drift: where the robot's own steps of the "
      "lattice A* walk end, from the grid goal.";
  const bool checks = replays_ok == replays && engine_ok == total_goals && astar_ok == total_goals && rounding_ok;
  if (!checks || agree + exhausted != total_goals) {
    res.verdict = support::Verdict::failed;
    res.reason = "a certificate or a replay failed, or engine and lattice A* disagree (" + std::to_string(agree) + "/" +
                 std::to_string(total_goals) + " agree" + (first_error.empty() ? "" : "; first error: " + first_error) +
                 ")";
  } else if (uturn_all != resolutions.size() || exhausted > 0) {
    res.verdict = support::Verdict::deviates;
    res.reason = uturn_all != resolutions.size()
                     ? "the U-turn property fails at " + std::to_string(resolutions.size() - uturn_all) + " resolution(s)"
                     : std::to_string(exhausted) + " lattice A* queries stopped at their expansion limit";
  } else {
    res.verdict = support::Verdict::reproduced;
  }
  return res;
}

}  // namespace

support::Claim hrp2_as_2cm_claim(Hrp2Sources sources) {
  return support::Claim{"hrp2-as-2cm", "§2.1, Def. 2.2.4, Thm 2.2.2, App. A", "HRP-2's stepping as a 2-counter machine",
                        "Discrete stepping capabilities can be seen as 2-counter machines (§2.1), with the U-turn "
                        "property natural for biped robots (§2.2.2); efficient techniques for the machines then apply "
                        "to footstep planning",
                        [sources](const support::ClaimContext& ctx) { return run(sources, ctx); }};
}

}  // namespace footlab::automata
