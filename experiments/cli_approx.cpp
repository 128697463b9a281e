// footlab approx build|eval|test|render: the adaptive sign approximation of Ch. 3, §3.3.
#include <charconv>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "planners/approx/accuracy.hpp"
#include "planners/approx/approximator.hpp"
#include "planners/approx/compiled.hpp"
#include "planners/approx/expression.hpp"
#include "planners/approx/format.hpp"
#include "planners/approx/render.hpp"
#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"
#include "support/progress.hpp"

namespace footlab::experiments {

namespace {

namespace ax = planners::approx;

struct BuildOptions {
  std::string function, box, output, variant = "uniform", basis = "affine";
  std::size_t samples = 0, per_visit = 10, nmax = 50;
  double p_frontier = 0.5, p_positive = 0.5;
  std::uint64_t seed = kDefaultSeed;
  bool json = false;
};

void run_build(const BuildOptions& o) {
  const ax::Box box = ax::parse_box(o.box, "--box");
  if (box.dimension() > 32) throw InputError("--box", "at most 32 dimensions");
  if (o.samples < 1) throw InputError("--samples", "must be at least 1");
  ax::Parameters p;
  p.samples_per_visit = o.per_visit;
  p.max_samples_per_fit = o.nmax;
  p.frontier_probability = o.p_frontier;
  p.positive_probability = o.p_positive;
  p.variant = ax::parse_variant(o.variant, "--variant");
  p.seed = o.seed;
  ax::validate(p, "--per-visit/--nmax/--p-frontier/--p-positive");
  const ax::Basis basis = ax::Basis::named(o.basis, box.dimension(), "--basis");
  ax::Approximator a(box, ax::function_from_text(o.function, box.dimension(), "--function"), basis, p);
  const auto start = std::chrono::steady_clock::now();
  {
    support::Progress progress("approx build", o.samples);
    while (a.sample_count() < o.samples) {
      const std::size_t before = a.sample_count();
      a.iterate();
      progress.advance(a.sample_count() - before);
    }
    progress.finish();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ax::Provenance prov;
  prov.function = o.function;
  const ax::CompiledApproximation c = ax::compile(a, prov);
  ax::save(c, o.output);
  const support::Json report = {{"output", o.output},
                                {"function", o.function},
                                {"box", ax::format_box(box)},
                                {"variant", o.variant},
                                {"basis", basis.name()},
                                {"seed", o.seed},
                                {"samples", a.sample_count()},
                                {"iterations", a.iterations()},
                                {"leaves", c.data().leaf_count()},
                                {"positive_leaves", a.leaf_count(ax::LeafKind::positive)},
                                {"negative_leaves", a.leaf_count(ax::LeafKind::negative)},
                                {"frontier_leaves", a.leaf_count(ax::LeafKind::frontier)},
                                {"nodes", c.data().nodes.size()},
                                {"depth", c.depth()},
                                {"seconds", seconds}};
  if (o.json) return print_json(report);
  std::cout << a.sample_count() << " samples, " << c.data().leaf_count() << " leaves (depth " << c.depth()
            << "), seed " << o.seed << " -> " << o.output << "\n";
}

struct EvalOptions {
  std::string file, points;
};

void run_eval(const EvalOptions& o) {
  const ax::CompiledApproximation c = ax::load(o.file);
  const std::size_t m = c.dimension();
  const std::vector<double> pts = read_points(o.points, m);
  std::string out;
  for (std::size_t i = 0; i < pts.size() / m; ++i) out += support::format_number(c.evaluate(&pts[i * m])) + "\n";
  std::cout << out;
}

struct TestOptions {
  std::string file, function;
  std::size_t points = 0;
  std::uint64_t seed = kDefaultSeed;
  bool json = false;
};

void run_test(const TestOptions& o) {
  const ax::CompiledApproximation c = ax::load(o.file);
  if (o.points < 1) throw InputError("--points", "must be at least 1");
  const ax::Function f = ax::function_from_text(o.function, c.dimension(), "--function");
  const std::vector<double> pts = ax::uniform_points(c.data().box, o.points, o.seed);
  ax::SignAccuracy acc;
  const std::size_t m = c.dimension();
  for (std::size_t i = 0; i < o.points; ++i) acc.add(f(&pts[i * m]), c.evaluate(&pts[i * m]));
  support::Json report = acc.to_json();
  report["file"] = o.file;
  report["function"] = o.function;
  report["seed"] = o.seed;
  report["built_with_seed"] = c.data().provenance.seed;
  if (o.json) return print_json(report);
  std::cout << "accuracy " << acc.accuracy() << " on " << o.points << " uniform test points (seed " << o.seed
            << ")\nfalse-positive rate " << acc.false_positive_rate() << ", false-negative rate "
            << acc.false_negative_rate() << "\ncorrect when positive " << acc.positive_predictive_value()
            << ", correct when negative " << acc.negative_predictive_value() << "\n";
}

struct RenderOptions {
  std::string file, output, mesh;
  int resolution = 0;  // 0: 200 (2D grid) or 64 (3D mesh)
  bool json = false;
};

void run_render(RenderOptions o) {
  const ax::CompiledApproximation c = ax::load(o.file);
  const std::string mesh_path = o.mesh.empty() ? support::beside(o.output, ".obj").string() : o.mesh;
  if (c.dimension() == 3) support::ensure_outputs_writable({{"-o", o.output}, {o.mesh.empty() ? "-o's mesh" : "--mesh", mesh_path}});
  if (o.resolution == 0) o.resolution = c.dimension() == 2 ? 200 : 64;
  if (o.resolution < 2 || o.resolution > 1024) throw InputError("--resolution", "must lie in 2..1024");
  support::Json report = {{"figure", o.output}, {"seed", c.data().provenance.seed}};
  if (c.dimension() == 2) {
    ax::render_2d(c, o.output, o.resolution);
  } else if (c.dimension() == 3) {
    const ax::Mesh mesh = ax::zero_level_mesh(c, o.resolution);
    ax::write_obj(mesh, mesh_path);
    // The picture from a coarser grid when the mesh is fine, to keep the figure small.
    const ax::Mesh picture = o.resolution > 24 ? ax::zero_level_mesh(c, 24) : mesh;
    ax::render_3d_picture(picture, c.data().box, o.output);
    report["mesh"] = mesh_path;
    report["triangles"] = mesh.triangles.size();
  } else {
    throw InputError(o.file, "render draws 2- and 3-dimensional approximations; this one has " +
                                 std::to_string(c.dimension()) + " dimensions");
  }
  if (o.json) return print_json(report);
  std::cout << "wrote " << o.output << (report.contains("mesh") ? " and " + report["mesh"].get<std::string>() : "")
            << "\n";
}

}  // namespace

void add_approx_commands(CLI::App& root) {
  CLI::App* cmd = root.add_subcommand("approx", "Adaptive sign approximation of a function (Ch. 3, §3.3)");
  cmd->require_subcommand(1);

  auto b = std::make_shared<BuildOptions>();
  CLI::App* build = cmd->add_subcommand("build", "Run Algorithm 1 on C (an expression over x1..xm, or @name) and compile it");
  build->add_option("--function", b->function, "C as a muparser expression over x1 ... xm, or @name of a built-in")->required();
  build->add_option("--box", b->box, "B0 as a1,b1,...,am,bm")->required();
  build->add_option("--samples", b->samples, "Total number of samples of C")->required();
  build->add_option("--variant", b->variant, "Sampling (§3.3.2): uniform, farthest or spill")->capture_default_str();
  build->add_option("--basis", b->basis, "Local fit space: affine (3.6) or quadratic")->capture_default_str();
  build->add_option("--per-visit", b->per_visit, "N: samples per visit of a leaf")->capture_default_str();
  build->add_option("--nmax", b->nmax, "N_max: largest mixed sample set fitted without a split")->capture_default_str();
  build->add_option("--p-frontier", b->p_frontier, "Probability of picking a frontier leaf (Algorithm 2)")->capture_default_str();
  build->add_option("--p-positive", b->p_positive, "Then probability of a positive leaf (Algorithm 2)")->capture_default_str();
  add_seed_flag(*build, b->seed);
  build->add_option("-o,--output", b->output, "Approximation file (binary)")->required();
  build->add_flag("--json", b->json, "Print a JSON summary");
  build->callback([b] { run_build(*b); });

  auto e = std::make_shared<EvalOptions>();
  CLI::App* eval = cmd->add_subcommand("eval", "Print the approximation's value at every point of a file, one per line");
  eval->add_option("file", e->file, "Approximation file")->required();
  eval->add_option("--points", e->points, "Points file: one point per line, coordinates separated by spaces")->required();
  eval->callback([e] { run_eval(*e); });

  auto t = std::make_shared<TestOptions>();
  CLI::App* test = cmd->add_subcommand("test", "Sign accuracy on uniform test points (§3.5.1)");
  test->add_option("file", t->file, "Approximation file")->required();
  test->add_option("--function", t->function, "The true C (expression or @name)")->required();
  test->add_option("--points", t->points, "Number M of uniform test points")->required();
  add_seed_flag(*test, t->seed);
  test->add_flag("--json", t->json, "Print JSON");
  test->callback([t] { run_test(*t); });

  auto r = std::make_shared<RenderOptions>();
  CLI::App* render = cmd->add_subcommand("render", "2D: boxes, samples, zero level; 3D: zero-level mesh (OBJ) and picture");
  render->add_option("file", r->file, "Approximation file")->required();
  render->add_option("-o,--output", r->output, "Figure (.svg or .png)")->required();
  render->add_option("--mesh", r->mesh, "3D: mesh file (default: the figure's name with .obj)");
  render->add_option("--resolution", r->resolution, "Grid cells per axis: 2D zero-level contour (default 200), 3D mesh (default 64)");
  render->add_flag("--json", r->json, "Print JSON");
  render->callback([r] { run_render(*r); });
}

}  // namespace footlab::experiments
