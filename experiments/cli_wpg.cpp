// footlab wpg step|transitions|sequence: the half-step walking pattern generator (Ch. 4.2),
// step feasibility f_sigma (§3.1) and the transition model (§5.1.1).
#include <iostream>
#include <numbers>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "experiments/planner_flags.hpp"
#include "experiments/wpg_reports.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/trajectory_io.hpp"
#include "planners/wpg/transition_model.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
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
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("--step", o->step, "x,y,theta_deg of the landing foot in the support foot's frame")->required();
  cmd->add_option("--support", o->support, "support foot: left or right")->capture_default_str();
  cmd->add_option("--sigma-zd", o->margins.zd, "sigma_ZD: bound on the max ZMP deviation (m)")->capture_default_str();
  cmd->add_option("--sigma-vz", o->margins.vz, "sigma_VZ: bound on the mean squared ZMP deviation (m^2)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    const std::vector<double> v = parse_number_list(o->step, "--step");
    if (v.size() != 3) throw InputError("--step", "expected x,y,theta_deg");
    const robot::Robot r = o->robot.load();
    const StepReport report = step_report(r, parse_side(o->support, "--support"), v[0], v[1], v[2], o->margins);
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
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("-o,--output", o->output, "MODEL.json to write")->required();
  cmd->add_option("--jobs", o->jobs, "worker threads")->capture_default_str();
  cmd->add_flag("--json", o->json, "print the counts as JSON");
  cmd->callback([o] {
    const robot::Robot r = o->robot.load();
    const wpg::TransitionGrid grid;
    const auto verdicts = wpg::evaluate_grid(r, grid, o->jobs, !o->json);
    const support::Json model = wpg::model_json(r, grid, verdicts);
    support::write_file_atomic(o->output, model.dump(1) + "\n");
    const support::Json summary = {{"output", o->output}, {"counts", model["counts"]}, {"thesis_kept", 276}};
    if (o->json) return print_json(summary);
    std::cout << "kept " << model["counts"]["kept"] << " of " << grid.size() << " transitions (thesis: 276 of 600) -> "
              << o->output << "\n";
  });
}

void add_sequence(CLI::App& wpg) {
  auto* cmd = wpg.add_subcommand("sequence", "sample a walk of transitions (STEPS.json) at 5 ms into TRAJ.csv");
  struct Options {
    RobotOption robot;
    std::string steps, output;
    bool smooth = false, json = false, thesis_form = false;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("steps", o->steps, "STEPS.json")->required();
  cmd->add_flag("--thesis-form", o->thesis_form,
                "half-steps of the thesis's form (cubic ZMP shift, CoM velocity not zero at the ends) instead of at rest");
  cmd->add_option("-o,--output", o->output, "TRAJ.csv to write (TRAJ.json beside it)")->required();
  cmd->add_flag("--smooth", o->smooth, "set the overlaps by the dichotomy of §4.2.2");
  cmd->add_flag("--json", o->json, "print TRAJ.json on stdout");
  cmd->callback([o] {
    const robot::Robot r = o->robot.load();
    const wpg::StepsFile steps = wpg::read_steps_file(o->steps);
    SequenceReport report = sequence_report(r, steps, o->smooth, o->thesis_form);
    const wpg::Sequence& seq = report.sequence;
    const std::vector<wpg::Sample>& samples = report.samples;
    const bool reachable = report.reachable;
    wpg::write_trajectory_csv(o->output, r, samples);
    std::filesystem::path json_path = o->output;
    json_path.replace_extension(".json");
    support::Json& doc = report.doc;
    doc["csv"] = o->output;
    support::write_file_atomic(json_path, doc.dump(1) + "\n");
    if (o->json) return print_json(doc);
    std::cout << seq.size() << " half-steps, " << samples.size() << " samples, duration " << seq.duration()
              << " s -> " << o->output << ", " << json_path.string()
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
