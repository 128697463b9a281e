// footlab simulate: a planned walk (TRAJ.csv) executed by the simulated robot (planners/simulation,
// DART 6.12), with the verdict of docs/simulation.md.
#include <iostream>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "planners/simulation/figures.hpp"
#include "planners/simulation/sim_files.hpp"
#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::experiments {

void add_simulate_commands(CLI::App& root) {
  using namespace planners;
  auto* cmd = root.add_subcommand("simulate", "run a planned walk (TRAJ.csv) in a rigid-body simulation (DART): does the robot fall, slip or touch a box?");
  struct Options {
    std::string robot = robot::default_robot_path().string(), trajectory, env, output, plot, plot_compare, detector = "fcl";
    std::vector<double> window;
    simulation::SimulationOptions sim;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("trajectory", o->trajectory, "TRAJ.csv (the columns of wpg sequence), in the scene's frame")->required();
  cmd->add_option("--env", o->env, "ENV.json: its boxes become static bodies");
  cmd->add_option("-o,--output", o->output, "SIM.csv to write (SIM.json beside it)");
  cmd->add_option("--robot", o->robot, "Robot file (YAML) with its simulation section")->capture_default_str();
  cmd->add_option("--friction", o->sim.friction, "Coulomb friction coefficient of every contact")->capture_default_str();
  cmd->add_option("--detector", o->detector, "collision detector: fcl, fcl-mesh (DART's default) or dart")->capture_default_str();
  cmd->add_option("--plot", o->plot, "also plot planned vs simulated ZMP (FIG.svg|png) the waist height (FIG_waist) and tilt (FIG_tilt)");
  cmd->add_option("--plot-compare", o->plot_compare,
                  "also run the motion open loop and plot its ZMP, the stabilized one's and the planned one (FIG.svg|png: y, FIG_x: x)");
  cmd->add_option("--window", o->window, "T0 T1: the time window (s) of --plot-compare")->expected(2);
  cmd->add_flag("--rigid-soles", o->sim.rigid_soles,
                "the feet's boxes on the floor as rigid contacts, without the soles' rubber layer (for comparison)");
  cmd->add_flag("--open-loop", o->sim.open_loop,
                "the planned joint angles alone, without the stabilizer's ankle corrections (docs/simulation.md)");
  cmd->add_flag("--json", o->json, "print SIM.json on stdout");
  cmd->callback([o] {
    if (!(o->sim.friction > 0 && o->sim.friction <= 10)) throw InputError("--friction", "must lie in (0, 10]");
    o->sim.detector = simulation::parse_detector(o->detector, "--detector");
    if (!o->plot_compare.empty() && o->sim.open_loop)
      throw InputError("--plot-compare", "compares the stabilized robot with the open-loop one: drop --open-loop");
    if (!o->window.empty() && !(o->window[0] < o->window[1])) throw InputError("--window", "expected T0 < T1");
    const robot::Robot r = robot::load_robot(o->robot);
    const simulation::SimulationModel model = simulation::load_simulation_model(o->robot);
    const simulation::PlannedMotion motion = simulation::read_planned_motion(o->trajectory, r);
    std::vector<scene::Box> boxes;
    if (!o->env.empty()) boxes = scene::read_scene(o->env, r).boxes;
    const simulation::SimulationTrace trace = simulation::simulate(r, model, motion, boxes, o->sim);
    const simulation::Thresholds th;
    const simulation::SimulationVerdict verdict = simulation::judge(r, trace, th);
    support::Json doc = simulation::simulation_json(model, o->sim, trace, verdict, th);
    doc["trajectory"] = o->trajectory;
    doc["env"] = o->env.empty() ? support::Json(nullptr) : support::Json(o->env);
    doc["robot"] = r.to_json();
    if (!o->output.empty()) {
      std::filesystem::path json_path = o->output;
      json_path.replace_extension(".json");
      simulation::write_simulation_csv(o->output, trace);
      doc["csv"] = o->output;
      support::write_file_atomic(json_path, doc.dump(1) + "\n");
    }
    if (!o->plot.empty()) simulation::plot_simulation(trace, r, o->plot);
    if (!o->plot_compare.empty()) {
      simulation::SimulationOptions open_loop = o->sim;
      open_loop.open_loop = true;
      std::optional<std::array<double, 2>> window;
      if (!o->window.empty()) window = std::array<double, 2>{o->window[0], o->window[1]};
      simulation::plot_zmp_with_and_without_stabilizer(trace, simulation::simulate(r, model, motion, boxes, open_loop),
                                                       o->plot_compare, window);
    }
    if (o->json) return print_json(doc);
    std::cout << (verdict.passed() ? "passed" : "failed") << ": " << motion.duration() << " s planned, "
              << trace.simulated_seconds << " s simulated; fell " << (verdict.fell ? "yes" : "no") << ", slipped "
              << (verdict.slipped ? "yes" : "no") << ", obstacle contacts " << verdict.obstacle_contacts
              << ", max |ZMP - planned| " << verdict.max_zmp_distance << " m, max joint error "
              << verdict.max_tracking_error << " rad\n";
    for (const std::string& reason : verdict.reasons) std::cout << "  " << reason << "\n";
  });
}

}  // namespace footlab::experiments
