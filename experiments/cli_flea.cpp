// footlab flea ... and footlab phi ...: the continuous footprint planning of Chapter 6.
#include <iostream>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "geometry/draw.hpp"
#include "geometry/draw_phi.hpp"
#include "geometry/environment.hpp"
#include "geometry/flea.hpp"
#include "geometry/phi_convert.hpp"
#include "geometry/phi_instances.hpp"
#include "geometry/phi_io.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"

namespace footlab::experiments {

void add_phi_commands(CLI::App& root);

namespace {

void run_flea_plan(const std::string& env_path, const std::string& lmax_text, bool json,
                   const std::string& svg) {
  using namespace geometry;
  Environment env = read_environment(env_path);
  Rational l_max = parse_rational(lmax_text, "--lmax");
  if (l_max <= 0) throw InputError("--lmax", "must be positive");
  FleaPlan plan = plan_flea(env, l_max);
  if (auto why = check_flea_plan(env, plan); !why.empty())
    throw InternalError("flea plan failed its check: " + why);
  if (!svg.empty()) draw_flea_plan(env, plan, svg, "flea plan, l_max = " + to_string(l_max));
  if (json) {
    support::Json jumps = support::Json::array(), path = support::Json::array();
    for (Vec2 p : plan.jumps) jumps.push_back(point_json(p));
    for (Vec2 p : plan.disk_path) path.push_back(point_json(p));
    print_json({{"environment", env_path},
                {"l_max", to_string(l_max)},
                {"found", plan.found},
                {"jumps", jumps},
                {"jump_count", plan.found ? plan.jumps.size() - 1 : 0},
                {"disk_path", path},
                {"length", plan.length},
                {"lower_bound_length", plan.lower_bound_length},
                {"lower_bound_jumps", plan.lower_bound_jumps},
                {"certificate_pieces", plan.cover.size()},
                {"visibility_nodes", plan.graph_nodes},
                {"verified", true}});
    return;
  }
  if (!plan.found) {
    std::cout << "no weakly collision-free disk path from start to goal: no flea plan\n";
    return;
  }
  std::cout << "disk path: " << plan.disk_path.size() << " points, length " << plan.length << "\n"
            << "jumps: " << plan.jumps.size() - 1 << " (lower bound " << plan.lower_bound_jumps << ")\n"
            << "verified: every jump <= l_max, every landing point free, disk path weakly "
               "collision-free (" << plan.cover.size() << " certified pieces)\n";
}

support::Json path_json(const geometry::PhiPath& path) {
  support::Json configs = support::Json::array(), witnesses = support::Json::array();
  for (const auto& c : path.configs) configs.push_back(geometry::config_to_json(c));
  for (const auto& [l, r] : path.witnesses)
    witnesses.push_back(support::Json::array({geometry::point_json(l), geometry::point_json(r)}));
  return {{"path", configs}, {"witness_feet", witnesses}};
}

support::Json steps_json(const geometry::StepPlan& plan) {
  support::Json stances = support::Json::array(), witnesses = support::Json::array();
  for (const auto& s : plan.stances) stances.push_back(geometry::stance_to_json(s));
  for (const auto& w : plan.witnesses) witnesses.push_back(geometry::config_to_json(w));
  return {{"stances", stances}, {"witnesses", witnesses}};
}

// footlab phi convert FILE --env ENV: a steps file becomes a Φ path (§6.3), a path file becomes
// steps (§6.4); the result is verified before it is printed.
void run_phi_convert(const std::string& file, const std::string& env_path, bool json, const std::string& svg) {
  using namespace geometry;
  Environment env = read_environment(env_path);
  const PhiFile input = read_phi_file(file);
  const SteppingModel& model = input.spec.model;
  const char* definition = model.interior ? "Def. 6.5.1" : "Def. 6.2.2";
  if (input.steps) {
    const StepPlan& plan = *input.steps;
    if (auto why = check_step_plan(env, model, plan); !why.empty())
      throw InputError(file + ": stances", "not a collision-free sequence of feasible steps (" +
                                               std::string(definition) + "): " + why);
    auto res = steps_to_phi_path(env, model, plan);
    if (!res.failure.empty()) throw InternalError("steps -> Φ path failed its check: " + res.failure);
    if (!svg.empty())
      save_phi_plan_figure(env, model.params, res.path.configs, std::max<size_t>(1, res.path.configs.size() / 12),
                           plan.stances, svg, "steps -> weakly collision-free Φ path");
    support::Json out = path_json(res.path);
    out["direction"] = "steps_to_path";
    out["verified"] = true;
    if (json) print_json(out);
    else
      std::cout << plan.stances.size() - 1 << " steps -> Φ path of " << res.path.configs.size()
                << " configurations, certified weakly collision-free\n";
    return;
  }
  const std::vector<PhiConfig>& configs = input.path;
  const Stance &start = input.start, &goal = input.goal;
  auto cert = certify_phi_path(env, model.params, configs);
  if (!cert.failure.empty())
    throw InputError(file + ": path", "could not certify the path weakly collision-free: " + cert.failure);
  for (auto [name, s, c] : {std::tuple{"start", start, configs.front()}, std::tuple{"goal", goal, configs.back()}}) {
    if (!in_part(model.params, c, Part::left, s.left.p) || !in_part(model.params, c, Part::right, s.right.p))
      throw InputError(file + ": " + name, "the feet must lie in Φ_L and Φ_R of the path's end configuration");
    if (!stance_acceptable(model, s) || !stance_collision_free(env, model.params, s))
      throw InputError(file + ": " + name, "not an acceptable collision-free stance");
  }
  auto res = phi_path_to_steps(env, model, cert.path, start, goal);
  if (!res.failure.empty()) throw InternalError("Φ path -> steps failed: " + res.failure);
  if (!svg.empty())
    save_phi_plan_figure(env, model.params, configs, 1, res.plan.stances, svg,
                         "weakly collision-free Φ path -> feasible steps");
  support::Json out = steps_json(res.plan);
  out["direction"] = "path_to_steps";
  out["verified"] = true;
  if (json) print_json(out);
  else
    std::cout << "Φ path of " << configs.size() << " configurations -> " << res.plan.stances.size() - 1
              << " feasible collision-free steps (" << definition << ")\n";
}

// footlab phi random: writes a random instance (environment + steps or path file).
void run_phi_random(const std::string& kind, bool interior, std::uint64_t seed, const std::string& env_out,
                    const std::string& out) {
  using namespace geometry;
  support::ensure_outputs_writable({{"--env-out", env_out}, {"--out", out}});
  ModelSpec spec{claim_model(interior), Rational(4, 5)};
  support::Json doc{{"model", model_to_json(spec)}};
  Environment env;
  if (kind == "steps") {
    auto inst = random_steps_instance(interior, seed);
    env = inst.env;
    auto steps = steps_json(inst.plan);
    doc["stances"] = steps["stances"];
    doc["witnesses"] = steps["witnesses"];
  } else if (kind == "path") {
    std::optional<PathInstance> inst;
    for (std::uint64_t k = 0; k < 100 && !(inst && inst->path); ++k) inst = random_path_instance(interior, seed + k);
    if (!inst || !inst->path) throw InternalError("no random path instance found");
    env = inst->env;
    support::Json configs = support::Json::array();
    for (const auto& c : inst->path->configs) configs.push_back(config_to_json(c));
    doc["path"] = configs;
    doc["start"] = stance_to_json(inst->start);
    doc["goal"] = stance_to_json(inst->goal);
  } else {
    throw InputError("--kind", "expected 'steps' or 'path'");
  }
  support::Json env_json = environment_to_json(env);
  support::write_file_atomic(env_out, env_json.dump(2) + "\n");
  doc["seed"] = seed;
  support::write_file_atomic(out, doc.dump(2) + "\n");
}

}  // namespace

void add_phi_commands(CLI::App& root) {
  auto* phi = root.add_subcommand("phi", "Φ and the equivalence of Thm 6.2.1 / 6.5.1 (§6.2–6.5)");
  phi->require_subcommand(1);
  auto* convert = phi->add_subcommand("convert", "steps file -> Φ path (§6.3), or path file -> steps (§6.4)");
  static std::string file, env_path, svg;
  static bool json = false;
  convert->add_option("FILE", file, "steps or path file (docs/formats-geometry.md)")->required();
  convert->add_option("--env", env_path, "environment JSON")->required();
  convert->add_flag("--json", json, "print the result as JSON");
  convert->add_option("--svg", svg, "write a figure (Figs. 6.7 / 6.10)");
  convert->callback([] { run_phi_convert(file, env_path, json, svg); });

  auto* random = phi->add_subcommand("random", "write a random instance for `phi convert`");
  static std::string kind = "steps", env_out, out;
  static bool interior = false;
  static std::uint64_t seed = kDefaultSeed;
  random->add_option("--kind", kind, "steps | path")->required();
  random->add_flag("--interior", interior, "Def. 6.5.1 / Thm 6.5.1 (Φ with δ) instead of Def. 6.2.2");
  add_seed_flag(*random, seed);
  random->add_option("--env-out", env_out, "environment file to write")->required();
  random->add_option("--out", out, "steps or path file to write")->required();
  random->callback([] { run_phi_random(kind, interior, seed, env_out, out); });

  auto* shape = phi->add_subcommand("shape", "draw Φ and its homotheties (Figs. 6.5, 6.11)");
  static std::string shape_svg, deltas = "0,0.4,-0.4";
  shape->add_option("--svg", shape_svg, "figure file")->required();
  shape->add_option("--deltas", deltas, "δ values, comma-separated, each in (-1, 1)");
  shape->callback([] {
    auto values = parse_number_list(deltas, "--deltas");
    for (double d : values)
      if (!(std::abs(d) < 1)) throw InputError("--deltas", "each δ must lie in (-1, 1)");
    geometry::save_phi_shape_figure(geometry::PhiParams{}, values, shape_svg);
  });
}

void add_geometry_commands(CLI::App& root) {
  auto* flea = root.add_subcommand("flea", "flea motion planning (§6.1)");
  flea->require_subcommand(1);
  auto* plan = flea->add_subcommand("plan", "shortest weakly collision-free disk path, then greedy jumps");
  static std::string env_path, lmax, svg;
  static bool json = false;
  plan->add_option("ENV", env_path, "environment JSON (docs/formats-geometry.md)")->required();
  plan->add_option("--lmax", lmax, "longest jump (decimal or p/q)")->required();
  plan->add_flag("--json", json, "print the result as JSON");
  plan->add_option("--svg", svg, "write a figure like Fig. 6.2 (.svg or .png)");
  plan->callback([] { run_flea_plan(env_path, lmax, json, svg); });
  add_phi_commands(root);

}

}  // namespace footlab::experiments
