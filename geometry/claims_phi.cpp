// Claim thm-6.2.1: both directions of Theorems 6.2.1 and 6.5.1 run as algorithms.
//  (a) random feasible collision-free step sequences -> Φ paths, certified weakly
//      collision-free (check_phi_path);
//  (b) Φ paths from a simple planner (straight line in R² × SO(2) × (-1, 1), else through one
//      random waypoint; certified) -> step sequences, each step checked feasible
//      (Def. 6.2.2 with its witness / Def. 6.5.1) and collision-free (check_step_plan).
#include <cmath>

#include "geometry/claims.hpp"
#include "geometry/draw_phi.hpp"
#include "geometry/phi_convert.hpp"
#include "geometry/phi_instances.hpp"
#include "support/csv.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"

namespace footlab::geometry {

namespace {

struct Outcome {
  bool applicable = false;  // (b): the simple planner found a certified Φ path
  std::string failure;      // empty: converted and verified
  std::size_t steps = 0, configs = 0;
  Environment env;
  StepPlan plan;
  std::vector<PhiConfig> path;
};

Outcome run_steps_to_path(bool interior, std::uint64_t seed) {
  SteppingModel model = claim_model(interior);
  StepsInstance inst = random_steps_instance(interior, seed);
  Outcome out;
  out.applicable = true;
  out.env = std::move(inst.env);
  out.plan = std::move(inst.plan);
  if (auto why = check_step_plan(out.env, model, out.plan); !why.empty()) {
    out.failure = "generated plan invalid: " + why;
    return out;
  }
  auto res = steps_to_phi_path(out.env, model, out.plan);
  out.failure = res.failure;
  out.steps = out.plan.stances.size() - 1;
  out.configs = res.path.configs.size();
  out.path = std::move(res.path.configs);
  return out;
}

Outcome run_path_to_steps(bool interior, std::uint64_t seed) {
  SteppingModel model = claim_model(interior);
  Outcome out;
  auto inst = random_path_instance(interior, seed);
  if (!inst || !inst->path) return out;
  out.applicable = true;
  out.env = std::move(inst->env);
  auto res = phi_path_to_steps(out.env, model, *inst->path, inst->start, inst->goal);
  out.failure = res.failure;
  out.steps = res.plan.stances.size() - 1;
  out.configs = res.samples;
  out.plan = std::move(res.plan);
  out.path = inst->path->configs;
  return out;
}

}  // namespace

support::ClaimResult run_thm_6_2_1(const support::ClaimContext& ctx) {
  const std::size_t count = ctx.quick() ? 100 : 500;
  // Kinds: 0 = Thm 6.2.1 (a), 1 = Thm 6.2.1 (b), 2 = Thm 6.5.1 (a), 3 = Thm 6.5.1 (b).
  const char* names[4] = {"6.2.1 steps->path", "6.2.1 path->steps", "6.5.1 steps->path", "6.5.1 path->steps"};
  std::vector<Outcome> outcomes(4 * count);
  support::Progress progress("thm-6.2.1", 4 * count, ctx.progress);
  support::parallel_for(4 * count, ctx.jobs, [&](std::size_t i) {
    std::size_t kind = i % 4;
    std::uint64_t seed = support::derive_seed(ctx.seed, i);
    bool interior = kind >= 2;
    outcomes[i] = kind % 2 == 0 ? run_steps_to_path(interior, seed) : run_path_to_steps(interior, seed);
    if (i >= 8) {  // keep the first instances for the figures only
      outcomes[i].env = {};
      outcomes[i].plan = {};
      outcomes[i].path.clear();
    }
    progress.advance();
  });
  progress.finish();

  support::CsvTable table({"instance", "direction", "applicable", "steps", "path_configurations", "verified"});
  std::size_t applicable[4] = {0, 0, 0, 0}, verified[4] = {0, 0, 0, 0};
  std::string first_failure;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& o = outcomes[i];
    std::size_t kind = i % 4;
    table.add_row({static_cast<long long>(i / 4), std::string(names[kind]), std::string(o.applicable ? "yes" : "no"),
                   static_cast<long long>(o.steps), static_cast<long long>(o.configs),
                   std::string(!o.applicable ? "" : o.failure.empty() ? "yes" : o.failure)});
    if (!o.applicable) continue;
    ++applicable[kind];
    if (o.failure.empty()) ++verified[kind];
    else if (first_failure.empty()) first_failure = std::string(names[kind]) + ": " + o.failure;
  }
  table.write(ctx.artifact("thm_6_2_1.csv"));

  const PhiParams params;
  save_phi_shape_figure(params, {0.0, 0.4, -0.4}, ctx.artifact("phi_shape.svg"));
  const auto& a = outcomes[0];
  save_phi_plan_figure(a.env, params, {}, 1, a.plan.stances, ctx.artifact("steps_circular_feet.svg"),
                       "a feasible collision-free step sequence with circular feet (Fig. 6.3)");
  save_phi_plan_figure(a.env, params, a.path, std::max<std::size_t>(1, a.path.size() / 12), a.plan.stances,
                       ctx.artifact("steps_to_phi_path.svg"),
                       "steps -> weakly collision-free Φ path (Figs. 6.7, 6.8)");
  const auto& b = outcomes[1];
  save_phi_plan_figure(b.env, params, b.path, 1, b.plan.stances, ctx.artifact("phi_path_to_steps.svg"),
                       "weakly collision-free Φ path -> feasible steps (Fig. 6.10)");

  support::ClaimResult result;
  result.artifacts = {"thm_6_2_1.csv", "phi_shape.svg", "steps_circular_feet.svg", "steps_to_phi_path.svg",
                      "phi_path_to_steps.svg"};
  bool all = true;
  for (int k = 0; k < 4; ++k) {
    result.measured[names[k]] = {{"applicable", applicable[k]}, {"verified", verified[k]}};
    result.comparisons.push_back({std::string("Thm ") + names[k] + ": conversions verified",
                                  "always possible (constructive proof)",
                                  std::to_string(verified[k]) + "/" + std::to_string(applicable[k])});
    all = all && verified[k] == applicable[k] && applicable[k] > 0;
  }
  result.measured["instances"] = count;
  result.ours = std::to_string(verified[0] + verified[1] + verified[2] + verified[3]) + "/" +
                std::to_string(applicable[0] + applicable[1] + applicable[2] + applicable[3]) +
                " conversions verified (6.2.1 a/b, 6.5.1 a/b)";
  result.details =
      "(a) Random walks of feasible steps (Def. 6.2.2 with a witness Φ per step; Def. 6.5.1 without), "
      "obstacles scattered between the feet; the Φ path is certified with witness feet whose depth in "
      "Φ's normalized frame exceeds the drift along each segment. (b) Φ paths from a straight-line / "
      "one-waypoint planner, certified the same way (instances where it finds none are not "
      "applicable), converted by Lemma 6.4.1; every step checked exactly. E_L is used in its "
      "corrected form (docs/flea-phi.md).";
  if (all) {
    result.verdict = support::Verdict::reproduced;
  } else {
    result.verdict = support::Verdict::deviates;
    result.reason = first_failure.empty() ? "a direction had no applicable instance" : "first failure: " + first_failure;
  }
  return result;
}

}  // namespace footlab::geometry
