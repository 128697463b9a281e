// footlab wpg step|transitions|sequence: the half-step walking pattern generator (Ch. 4.2),
// step feasibility f_sigma (§3.1) and the transition model (§5.1.1).
#include <iostream>
#include <numbers>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "experiments/planner_flags.hpp"
#include "experiments/wpg_reports.hpp"
#include "planners/preview/trajectory_io.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/motion_report.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/trajectory_io.hpp"
#include "planners/wpg/transition_model.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

namespace {

using namespace planners;

struct RobotOption {
  std::string path = robot::default_robot_path().string();
  void add(CLI::App& cmd) {
    cmd.add_option("--robot", path, "Robot and gait file (YAML)")->capture_default_str();
  }
  robot::Robot load() const { return robot::load_robot(path); }
};

void add_step(CLI::App& wpg) {
  auto* cmd = wpg.add_subcommand("step", "f_sigma (eq. 3.3) of one transition <Q_support, (x, y, theta), Q_other>");
  struct Options {
    RobotOption robot;
    std::string step, support = "left";
    wpg::Margins margins;
    bool json = false, filter = false;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("--step", o->step, "x,y,theta_deg of the landing foot in the support foot's frame")->required();
  cmd->add_option("--support", o->support, "support foot: left or right")->capture_default_str();
  cmd->add_option("--sigma-zd", o->margins.zd, "sigma_ZD: bound on the max ZMP deviation (m)")->capture_default_str();
  cmd->add_option("--sigma-vz", o->margins.vz, "sigma_VZ: bound on the mean squared ZMP deviation (m^2)")
      ->capture_default_str();
  cmd->add_flag("--dynamic-filter", o->filter,
                "f_sigma after the dynamic filter has moved the waist so that the multibody ZMP follows the pendulum's");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    const std::vector<double> v = parse_number_list(o->step, "--step");
    if (v.size() != 3) throw InputError("--step", "expected x,y,theta_deg");
    const robot::Robot r = o->robot.load();
    const StepReport report = step_report(r, parse_side(o->support, "--support"), v[0], v[1], v[2], o->margins, o->filter);
    const support::Json& doc = report.doc;
    const wpg::Feasibility& f = report.feasibility;
    if (o->json) return print_json(doc);
    std::cout << "f_sigma = " << (f.reachable ? std::to_string(f.f_sigma) : std::string("-inf (unreachable)"))
              << (f.f_sigma > 0 ? "  (feasible)\n" : "  (infeasible)\n")
              << "  self-collision:  min distance " << f.min_self_distance << " m   - sigma_SC -> " << f.sc_term << "\n"
              << "  joint limits:    min margin   " << f.min_joint_margin << " rad - sigma_JL -> " << f.jl_term << "\n"
              << "  ZMP deviation:   sigma_ZD - max " << f.max_zmp_deviation << " m -> " << f.zd_term << "\n"
              << "  ZMP variance:    sigma_VZ - mean square " << f.mean_square_deviation << " m^2 -> " << f.vz_term << "\n";
  });
}

void add_transitions(CLI::App& wpg) {
  auto* cmd = wpg.add_subcommand("transitions", "the transition model of §5.1.1 on the 15 x 8 x 5 grid");
  struct Options {
    RobotOption robot;
    std::string output;
    int jobs = support::hardware_jobs();
    bool json = false, heights = false;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("-o,--output", o->output, "MODEL.json to write")->required();
  cmd->add_option("--jobs", o->jobs, "worker threads")->capture_default_str();
  cmd->add_flag("--json", o->json, "print the counts as JSON");
  cmd->add_flag("--swing-heights", o->heights,
                "also evaluate every pair of the gait's swing heights (down, up): MODEL.json's \"swings\"");
  cmd->callback([o] {
    const robot::Robot r = o->robot.load();
    const wpg::TransitionGrid grid;
    const auto verdicts = wpg::evaluate_grid(r, grid, o->jobs, !o->json, o->heights);
    const support::Json model = wpg::model_json(r, grid, verdicts);
    support::write_file_atomic(o->output, model.dump(1) + "\n");
    support::Json summary = {{"output", o->output}, {"counts", model["counts"]}, {"thesis_kept", 276}};
    if (model.contains("swings")) summary["swings_kept"] = model["swings"]["kept"];
    if (o->json) return print_json(summary);
    std::cout << "kept " << model["counts"]["kept"] << " of " << grid.size() << " transitions (thesis: 276 of 600) -> "
              << o->output << "\n";
    if (model.contains("swings"))
      for (const auto& [pair, count] : model["swings"]["kept"].items())
        std::cout << "  swing heights " << pair << " m: " << count << " kept\n";
  });
}

void add_sequence(CLI::App& wpg) {
  auto* cmd = wpg.add_subcommand("sequence", "sample a walk of transitions (STEPS.json) at 5 ms into TRAJ.csv");
  struct Options {
    RobotOption robot;
    std::string steps, output;
    bool json = false;
    SequenceOptions motion;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("steps", o->steps, "STEPS.json")->required();
  cmd->add_option("--generator", o->motion.generator,
                  "halfstep: the half-steps of §4.2.1 (raw, or --smooth); preview: the CoM of the whole walk by "
                  "preview control (docs/wpg.md \"Speed\")")
      ->capture_default_str();
  cmd->add_flag("--thesis-form", o->motion.thesis_form,
                "half-steps of the thesis's form (cubic ZMP shift, CoM velocity not zero at the ends) instead of at rest");
  cmd->add_option("-o,--output", o->output, "TRAJ.csv to write (TRAJ.json beside it)")->required();
  cmd->add_flag("--smooth", o->motion.smooth, "set the overlaps by the dichotomy of §4.2.2");
  cmd->add_flag("--dynamic-filter", o->motion.dynamic_filter,
                "move the waist so that the multibody ZMP follows the pendulum's (Kajita et al. 2003's dynamic filter, "
                "over the whole walk; TRAJ.json's \"dynamic_filter\")");
  cmd->add_option("--single-support", o->motion.preview.timing.single_support, "preview: a swing's duration (s)")
      ->capture_default_str();
  cmd->add_option("--double-support", o->motion.preview.timing.double_support, "preview: a ZMP shift's duration (s)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print TRAJ.json on stdout");
  cmd->callback([o] {
    check_sequence_options(o->motion);
    const std::filesystem::path json_path = support::beside(o->output, ".json");
    support::ensure_outputs_writable({{"-o", o->output}, {"-o's TRAJ.json", json_path}});
    const robot::Robot r = o->robot.load();
    const wpg::StepsFile steps = wpg::read_steps_file(o->steps);
    SequenceReport report = sequence_report(r, steps, o->motion);
    wpg::write_trajectory_csv(o->output, r, report.samples);
    support::Json& doc = report.doc;
    doc["csv"] = o->output;
    support::write_file_atomic(json_path, doc.dump(1) + "\n");
    if (o->json) return print_json(doc);
    const bool preview = o->motion.generator == "preview";
    const std::size_t pieces = report.pieces;
    const double duration = report.duration_s;
    const bool reachable = report.reachable;
    std::cout << (preview ? std::to_string(pieces) + " steps (preview)" : std::to_string(pieces) + " half-steps") << ", "
              << report.samples.size() << " samples, duration " << duration << " s ("
              << duration / static_cast<double>(steps.steps.size()) << " s a step), checks "
              << (report.checks_pass ? "pass" : "FAIL") << " -> " << o->output << ", " << json_path.string()
              << (reachable ? "" : "  (warning: IK failed at some samples; their joint angles are 0)") << "\n";
  });
}

}  // namespace

void add_wpg_commands(CLI::App& root) {
  auto* wpg = root.add_subcommand("wpg", "half-step walking pattern generator, f_sigma, transition model (Ch. 3-5)");
  wpg->require_subcommand(1);
  add_step(*wpg);
  add_transitions(*wpg);
  add_sequence(*wpg);
}

}  // namespace footlab::experiments
