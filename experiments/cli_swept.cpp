// footlab swept build|query|mesh|render: the swept-volume approximations of §5.1.2.
#include <chrono>
#include <iostream>
#include <memory>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "experiments/planner_flags.hpp"
#include "experiments/mpi_items.hpp"
#include "planners/discrete/swept_mesh.hpp"
#include "planners/discrete/swept_render.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

namespace {

using namespace planners;
using discrete::SweptVolumes;

struct RobotFlag {
  std::string path = robot::default_robot_path().string();
  void add(CLI::App& cmd) { cmd.add_option("--robot", path, "Robot and gait file (YAML)")->capture_default_str(); }
  // The robot, which must be the one the volumes were built from when `volumes` is given.
  robot::Robot load(const SweptVolumes* volumes = nullptr) const {
    robot::Robot r = robot::load_robot(path);
    if (volumes && r.to_json() != volumes->robot_summary())
      throw InputError("--robot", "differs from the robot the swept volumes were built from");
    return r;
  }
};

void add_build(CLI::App& swept) {
  auto* cmd = swept.add_subcommand("build", "approximate the swept volume of every transition of the model (§5.1.2)");
  struct Options {
    RobotFlag robot;
    std::string model, output;
    discrete::SweptBuildOptions build;
    bool no_mesh = false, json = false, swing_heights = false;
  };
  auto o = std::make_shared<Options>();
  o->build.jobs = support::hardware_jobs();
  o->robot.add(*cmd);
  cmd->add_option("--model", o->model, "MODEL.json of `footlab wpg transitions` (default: computed in-process)");
  cmd->add_option("-o,--output", o->output, "SWEPT.bin to write")->required();
  cmd->add_option("--jobs", o->build.jobs, "worker threads")->capture_default_str();
  cmd->add_option("--samples", o->build.samples, "evaluations of C_z per volume")->capture_default_str();
  cmd->add_flag("--coarse", o->build.coarse, "quick build: " + std::to_string(o->build.coarse_samples) + " samples per volume");
  cmd->add_option("--margin", o->build.margin, "margin of C_z (m)")->capture_default_str();
  cmd->add_flag("--no-mesh", o->no_mesh, "do not mesh the zero levels");
  cmd->add_flag("--swing-heights", o->swing_heights,
                "without --model: one volume per kept pair of the gait's swing heights (the planners' model)");
  add_seed_flag(*cmd, o->build.seed);
  cmd->add_flag("--json", o->json, "print a JSON summary");
  cmd->callback([o] {
    const robot::Robot r = o->robot.load();
    if (o->build.jobs < 1) throw InputError("--jobs", "must be at least 1");
    if (!(o->build.margin >= 0 && o->build.margin < o->build.padding))
      throw InputError("--margin", "must lie in [0, " + std::to_string(o->build.padding) + ") m");
    // Under mpirun the volumes are built on the ranks (experiments/mpi_items.hpp); rank 0 keeps
    // the journal, prints and writes the file.
    std::unique_ptr<MpiSession> mpi;
    if (launched_by_mpi()) mpi = std::make_unique<MpiSession>();
    const bool root = !mpi || mpi->root();
    // --model: its "swings" when it has them (wpg transitions --swing-heights); computed: the
    // transitions at via_z, or with --swing-heights every kept pair of the gait's heights.
    const discrete::TransitionModel model =
        !o->model.empty()  ? discrete::read_swing_model(o->model, r)
        : o->swing_heights ? discrete::default_swing_model(r, o->build.jobs, !o->json && root)
                           : discrete::TransitionModel(discrete::default_transition_model(r, o->build.jobs, !o->json && root),
                                                       r.gait.via_z);
    discrete::SweptBuildOptions options = o->build;
    options.meshes = !o->no_mesh;
    options.progress = !o->json && root;
    if (root) options.journal = o->output + ".journal";
    if (mpi && mpi->ranks() > 1) options.distributor = mpi->distributor();
    if (!o->model.empty()) options.model_name = o->model;
    const auto start = std::chrono::steady_clock::now();
    const SweptVolumes volumes = SweptVolumes::build(r, model, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!root) return;
    volumes.save(o->output);
    support::Json summary = volumes.summary();
    summary["output"] = o->output;
    summary["wall_seconds"] = seconds;
    summary["jobs"] = options.jobs;
    summary["mpi_ranks"] = mpi ? mpi->ranks() : 0;
    summary["resumed_volumes"] = volumes.resumed_volumes();
    summary["model"] = o->model.empty() ? "computed (default grid of §5.1.1)" : o->model;
    if (o->json) return print_json(summary);
    std::cout << volumes.size() << " swept volumes (" << volumes.samples_per_volume() << " samples each"
              << (volumes.resumed_volumes() ? ", " + std::to_string(volumes.resumed_volumes()) + " resumed from the journal" : "")
              << ") in " << seconds << " s on "
              << (mpi ? std::to_string(mpi->ranks()) + " MPI ranks" : std::to_string(options.jobs) + " threads") << " -> "
              << o->output << "\n";
  });
}

void add_query(CLI::App& swept) {
  auto* cmd = swept.add_subcommand("query", "the sign of V_z (or of the direct C_z) at the points of a file");
  struct Options {
    RobotFlag robot;
    std::string file, points, support = "left";
    long long transition = -1;
    bool direct = false, json = false;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("swept", o->file, "SWEPT.bin")->required();
  cmd->add_option("--transition", o->transition, "transition index")->required();
  cmd->add_option("--points", o->points, "one point x y z per line, in the support foot's frame at the start")->required();
  cmd->add_option("--support", o->support, "support foot: left or right (the mirror image)")->capture_default_str();
  cmd->add_flag("--direct", o->direct, "evaluate C_z directly (distance to the legs at every sample)");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    const SweptVolumes v = SweptVolumes::load(o->file);
    const std::size_t i = check_transition(v, o->transition);
    const robot::Side side = parse_side(o->support);
    const std::vector<double> pts = read_points(o->points, 3);
    std::vector<double> values(pts.size() / 3);
    if (o->direct) {
      const discrete::SweptDistance C = v.direct(o->robot.load(&v), i);
      for (std::size_t k = 0; k < values.size(); ++k) values[k] = C.value(Eigen::Vector3d(&pts[3 * k]), side);
    } else {
      for (std::size_t k = 0; k < values.size(); ++k) values[k] = v.value(i, Eigen::Vector3d(&pts[3 * k]), side);
    }
    if (o->json) {
      support::Json rows = support::Json::array();
      for (std::size_t k = 0; k < values.size(); ++k)
        rows.push_back({{"point", {pts[3 * k], pts[3 * k + 1], pts[3 * k + 2]}}, {"value", values[k]}, {"inside", values[k] <= 0}});
      const auto t = v.transition(i, side);
      return print_json({{"transition", i}, {"support", o->support}, {"step", {t.x, t.y, t.yaw * 180 / 3.14159265358979323846}},
                         {"evaluation", o->direct ? "direct C_z" : "approximation V_z"}, {"points", rows}});
    }
    support::CsvTable table({"x", "y", "z", o->direct ? "C_z" : "V_z", "inside"});
    for (std::size_t k = 0; k < values.size(); ++k)
      table.add_row({pts[3 * k], pts[3 * k + 1], pts[3 * k + 2], values[k], static_cast<long long>(values[k] <= 0)});
    std::cout << table.str();
  });
}

void add_mesh(CLI::App& swept) {
  auto* cmd = swept.add_subcommand("mesh", "the zero-level surface of a volume as a PLY triangle mesh (Fig. 5.3)");
  struct Options {
    std::string file, output, support = "left";
    long long transition = -1;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("swept", o->file, "SWEPT.bin")->required();
  cmd->add_option("--transition", o->transition, "transition index")->required();
  cmd->add_option("--support", o->support, "support foot: left or right (the mirror image)")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "V.ply to write")->required();
  cmd->callback([o] {
    const SweptVolumes v = SweptVolumes::load(o->file);
    const std::size_t i = check_transition(v, o->transition);
    const robot::Side side = parse_side(o->support);
    const approx::Mesh mesh = v.mesh(i, side);
    discrete::write_ply(mesh, o->output);
    std::cout << mesh.vertices.size() << " vertices, " << mesh.triangles.size() << " triangles -> " << o->output << "\n";
  });
}

void add_render(CLI::App& swept) {
  auto* cmd = swept.add_subcommand("render", "a few volumes in three views, like Fig. 5.3 (SVG or PNG)");
  struct Options {
    RobotFlag robot;
    std::string file, output, transitions;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("swept", o->file, "SWEPT.bin")->required();
  cmd->add_option("--transitions", o->transitions, "comma-separated indices (default: four spread over the model)");
  cmd->add_option("-o,--output", o->output, "FIGURE.svg or .png")->required();
  cmd->callback([o] {
    const SweptVolumes v = SweptVolumes::load(o->file);
    const robot::Robot r = o->robot.load(&v);
    std::vector<std::size_t> chosen;
    if (o->transitions.empty()) {
      for (std::size_t k = 0; k < std::min<std::size_t>(4, v.size()); ++k) chosen.push_back(k * v.size() / 4 + v.size() / 8);
    } else {
      for (double t : parse_number_list(o->transitions, "--transitions")) chosen.push_back(check_transition(v, std::llround(t)));
    }
    std::vector<approx::Mesh> meshes;
    for (std::size_t i : chosen) meshes.push_back(v.mesh(i));
    discrete::render_swept_volumes(v, chosen, meshes, r, o->output);
    std::cout << chosen.size() << " volumes -> " << o->output << "\n";
  });
}

}  // namespace

void add_swept_commands(CLI::App& root) {
  auto* swept = root.add_subcommand("swept", "swept-volume approximations of the transitions (§5.1.2)");
  swept->require_subcommand(1);
  add_build(*swept);
  add_query(*swept);
  add_mesh(*swept);
  add_render(*swept);
}

}  // namespace footlab::experiments
