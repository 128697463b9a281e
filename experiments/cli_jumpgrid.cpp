// footlab jumpgrid solve|render|decode|random and footlab reduce 3sat-jumpgrid (§2.4, App. D).
#include <iostream>
#include <memory>

#include "experiments/cli_common.hpp"
#include "experiments/cli_reduce.hpp"
#include "experiments/commands.hpp"
#include "reductions/jumpgrid_3sat.hpp"
#include "reductions/jumpgrid_3sat_render.hpp"
#include "reductions/jumpgrid_random.hpp"
#include "reductions/jumpgrid_report.hpp"
#include "reductions/jumpgrid_render.hpp"
#include "reductions/jumpgrid_solve.hpp"
#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::experiments {

namespace {
using namespace reductions;

Cnf3 formula_of(const JumpInstance& instance, const std::string& where) {
  if (!instance.construction.is_object() || !instance.construction.contains("dimacs") ||
      !instance.construction["dimacs"].is_string())
    throw InputError(where + ": construction.dimacs", "the instance was not made by `footlab reduce 3sat-jumpgrid`");
  return parse_dimacs_3cnf(instance.construction["dimacs"].get<std::string>(), where + ": construction.dimacs");
}

bool is_3sat_instance(const JumpInstance& instance) {
  return instance.construction.is_object() && instance.construction.value("reduction", std::string()) == "3sat-jumpgrid";
}

// Zoomed windows where the path meets the first and the last sieve (or, without a path that
// decodes, where lane 0 meets the first sieve).
std::vector<JumpRenderInset> sieve_insets(const JumpInstance& instance, const Cnf3& formula,
                                          const std::vector<LatticePoint>& path) {
  constexpr std::int64_t half = 20;
  if (const auto decoded = decode_path(instance, formula, path))
    return {{decoded->crossings.front(), half, "path at the first sieve"},
            {decoded->crossings.back(), half, "path at the last sieve"}};
  const SieveLayout layout = plan_sieve_layout(formula);
  return {{lattice_point(instance, {layout.sieves.front().time, 0}), half, "lane 0 at the first sieve"}};
}

struct SolveOptions {
  std::string instance, path, solver = "bitset";
  std::uint64_t max_cells = kDefaultMaxCells;
  bool json = false;
};

void run_solve(const SolveOptions& o) {
  const JumpInstance instance = read_jump_instance(o.instance);
  support::Json doc = solve_jump_report(instance, o.solver, o.instance, o.max_cells);
  doc["instance"] = o.instance;
  if (!o.path.empty()) support::write_file_atomic(o.path, doc.dump(1) + "\n");
  if (o.json) return print_json(doc);
  if (!doc["jumps"].is_null())
    std::cout << "minimum jumps: " << doc["jumps"].get<std::int64_t>() << " (path of " << doc["path"].size()
              << " points checked)";
  else
    std::cout << "unreachable";
  if (instance.ref) std::cout << ", ref " << *instance.ref;
  const support::Json& stats = doc["stats"];
  std::cout << "\nbox: " << stats["cells"].get<std::uint64_t>() << " points, raster "
            << stats["raster_seconds"].get<double>() << " s, search " << stats["search_seconds"].get<double>() << " s, "
            << stats["memory_bytes"].get<std::uint64_t>() / (1 << 20) << " MiB\n";
  if (!o.path.empty()) std::cout << "path written to " << o.path << "\n";
}

struct RenderOptions {
  std::string instance, path, output, title;
  int width = 900;
  bool sieves = false;
};

void run_render(const RenderOptions& o) {
  const JumpInstance instance = read_jump_instance(o.instance);
  JumpRenderOptions options;
  options.title = o.title;
  options.width = o.width;
  if (!o.path.empty()) {
    options.path = read_jump_path(o.path);
    if (auto error = path_error(instance, options.path)) throw InputError(o.path, "not a valid path: " + *error);
  }
  if (o.sieves) {
    if (!is_3sat_instance(instance))
      throw InputError(o.instance, "--sieves draws instances made by `footlab reduce 3sat-jumpgrid` only");
    render_sieve_view(instance, formula_of(instance, o.instance), options.path, {1, o.title, o.width}, o.output);
  } else {
    if (is_3sat_instance(instance)) options.insets = sieve_insets(instance, formula_of(instance, o.instance), options.path);
    render_jump_instance(instance, options, o.output);
  }
  std::cout << "wrote " << o.output << "\n";
}

struct DecodeOptions {
  std::string instance, path;
  bool json = false;
};

void run_decode(const DecodeOptions& o) {
  const JumpInstance instance = read_jump_instance(o.instance);
  const Cnf3 formula = formula_of(instance, o.instance);
  std::vector<LatticePoint> path;
  if (!o.path.empty()) {
    path = read_jump_path(o.path);
    if (auto error = path_error(instance, path)) throw InputError(o.path, "not a valid path: " + *error);
  } else {
    path = solve_instance(instance).path;
  }
  const auto decoded = decode_path(instance, formula, path);
  support::Json doc = {{"instance", o.instance},
                       {"jumps", path.empty() ? support::Json() : support::Json(path.size() - 1)},
                       {"ref", *instance.ref},
                       {"decoded", decoded.has_value()}};
  if (decoded) {
    doc["lane"] = decoded->lane;
    doc["slots"] = decoded->slots;
    support::Json values = support::Json::array();
    for (bool v : decoded->assignment) values.push_back(v);
    doc["assignment"] = values;
    doc["satisfies"] = decoded->satisfies;
  }
  if (o.json) return print_json(doc);
  if (!decoded) {
    std::cout << "the path has " << (path.empty() ? std::string("no") : std::to_string(path.size() - 1))
              << " jumps, not ref = " << *instance.ref << ": it encodes no assignment (formula unsatisfiable)\n";
    return;
  }
  std::cout << "lane " << decoded->lane << " (v_i true iff lane mod p_i = 1): ";
  for (std::size_t i = 0; i < decoded->assignment.size(); ++i)
    std::cout << (i ? " " : "") << "v" << i + 1 << "=" << decoded->assignment[i];
  std::cout << (decoded->satisfies ? "  satisfies the formula\n" : "  does NOT satisfy the formula\n");
}

struct ReduceOptions {
  std::string formula, output;
  bool json = false;
};

void run_reduce(const ReduceOptions& o) {
  const Cnf3 formula = read_dimacs_3cnf(o.formula);
  const JumpInstance instance = reduce_3sat_to_jumpgrid(formula);
  support::write_file_atomic(o.output, jump_instance_to_json(instance).dump() + "\n");
  support::Json doc = jumpgrid_reduction_summary(formula, instance);
  doc["formula"] = o.formula;
  doc["instance"] = o.output;
  if (o.json) return print_json(doc);
  std::cout << "wrote " << o.output << ": " << instance.polygons.size() << " polygons, " << vertex_count(instance)
            << " vertices, ref " << *instance.ref << ", box of " << box_cells_text(instance) << " points\n";
}

struct RandomOptions {
  RandomJumpOptions shape;
  std::string output;
  std::uint64_t seed = kDefaultSeed;
};

void run_random(const RandomOptions& o) {
  if (o.shape.width < 2 || o.shape.height < 2) throw InputError("--width/--height", "must be at least 2");
  if (o.shape.tile < 3) throw InputError("--tile", "must be at least 3");
  if (!(o.shape.density >= 0 && o.shape.density <= 1)) throw InputError("--density", "must be in [0, 1]");
  const JumpInstance instance = random_jump_instance(o.shape, o.seed);
  support::Json doc = jump_instance_to_json(instance);
  support::write_file_atomic(o.output, doc.dump() + "\n");
  std::cout << "wrote " << o.output << ": " << instance.polygons.size() << " polygons, box of "
            << box_cells_text(instance) << " points (seed " << o.seed << ")\n";
}

}  // namespace

void add_jumpgrid_commands(CLI::App& root) {
  CLI::App* jg = root.add_subcommand("jumpgrid", "The 2D discrete jump shortest path problem (§2.4, App. D)");
  jg->require_subcommand(1);

  auto solve_opts = std::make_shared<SolveOptions>();
  CLI::App* solve = jg->add_subcommand("solve", "Minimum number of jumps from S to G and one optimal path");
  solve->add_option("instance", solve_opts->instance, "Instance JSON")->required();
  solve->add_option("--path", solve_opts->path, "Write {jumps, path, stats} JSON to this file");
  solve->add_option("--solver", solve_opts->solver, "bitset (default) or queue (reference)")->capture_default_str();
  solve->add_option("--max-cells", solve_opts->max_cells, "Refuse boxes with more lattice points")->capture_default_str();
  solve->add_flag("--json", solve_opts->json, "Print the answer as JSON");
  solve->callback([solve_opts] { run_solve(*solve_opts); });

  auto render_opts = std::make_shared<RenderOptions>();
  CLI::App* render = jg->add_subcommand("render", "Draw the obstacles, S, G and a path (SVG or PNG)");
  render->add_option("instance", render_opts->instance, "Instance JSON")->required();
  render->add_option("--path", render_opts->path, "Path JSON written by `jumpgrid solve --path`");
  render->add_option("-o,--output", render_opts->output, "Figure to write (.svg or .png)")->required();
  render->add_option("--title", render_opts->title, "Figure title");
  render->add_option("--width", render_opts->width, "Width in pixels")->capture_default_str();
  render->add_flag("--sieves", render_opts->sieves,
                   "3-SAT instances: the reference lattice around the path's lane (time t = X + Z across, u = X - Z up)");
  render->callback([render_opts] { run_render(*render_opts); });

  auto decode_opts = std::make_shared<DecodeOptions>();
  CLI::App* decode = jg->add_subcommand("decode", "Read the assignment off an optimal path of a 3-SAT instance");
  decode->add_option("instance", decode_opts->instance, "Instance JSON made by `reduce 3sat-jumpgrid`")->required();
  decode->add_option("--path", decode_opts->path, "Path JSON (default: solve the instance)");
  decode->add_flag("--json", decode_opts->json, "Print the answer as JSON");
  decode->callback([decode_opts] { run_decode(*decode_opts); });

  auto random_opts = std::make_shared<RandomOptions>();
  CLI::App* random = jg->add_subcommand("random", "A random instance of disjoint rectangles and triangles");
  random->add_option("-o,--output", random_opts->output, "Instance JSON to write")->required();
  random->add_option("--width", random_opts->shape.width, "Lattice points along x")->capture_default_str();
  random->add_option("--height", random_opts->shape.height, "Lattice points along y")->capture_default_str();
  random->add_option("--tile", random_opts->shape.tile, "Tile side (one obstacle per tile at most)")->capture_default_str();
  random->add_option("--density", random_opts->shape.density, "Probability of an obstacle per tile")->capture_default_str();
  add_seed_flag(*random, random_opts->seed);
  random->callback([random_opts] { run_random(*random_opts); });

  auto reduce_opts = std::make_shared<ReduceOptions>();
  CLI::App* reduce = reduce_command(root).add_subcommand("3sat-jumpgrid", "3-SAT (DIMACS) -> jump grid (App. D)");
  reduce->add_option("formula", reduce_opts->formula, "DIMACS CNF, every clause 3 literals over distinct variables")
      ->required();
  reduce->add_option("-o,--output", reduce_opts->output, "Instance JSON to write")->required();
  reduce->add_flag("--json", reduce_opts->json, "Print the summary as JSON");
  reduce->callback([reduce_opts] { run_reduce(*reduce_opts); });
}

}  // namespace footlab::experiments
