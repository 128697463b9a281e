// footlab wpg step|transitions|sequence: the half-step walking pattern generator (Ch. 4.2),
// step feasibility f_sigma (§3.1) and the transition model (§5.1.1).
#include <iostream>
#include <numbers>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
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

robot::Side parse_side(const std::string& text, const std::string& flag) {
  if (text == "left") return robot::Side::left;
  if (text == "right") return robot::Side::right;
  throw InputError(flag, "expected left or right, got '" + text + "'");
}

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
    const robot::Side support = parse_side(o->support, "--support");
    const wpg::Placement step{v[0], v[1], v[2] * std::numbers::pi / 180};
    const wpg::Sequence seq = wpg::make_walk(r, support, {step});
    const robot::SelfCollision collision(r);
    const wpg::Feasibility f = wpg::evaluate_feasibility(r, collision, wpg::sample(r, seq, r.gait.sample_dt), o->margins);
    support::Json doc = f.to_json();
    doc["step"] = {{"x", v[0]}, {"y", v[1]}, {"theta_deg", v[2]}, {"support", o->support}};
    doc["margins"] = {{"sigma_sc_m", o->margins.sc}, {"sigma_jl_rad", o->margins.jl},
                      {"sigma_zd_m", o->margins.zd}, {"sigma_vz_m2", o->margins.vz}};
    doc["feasible"] = f.f_sigma > 0;
    doc["robot"] = r.to_json();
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

// --generator preview: the execution generator of planners/preview/execution.hpp on the same
// steps, into the same TRAJ.csv columns.
void write_preview_sequence(const robot::Robot& r, const wpg::StepsFile& steps, const preview::ExecutionParameters& p,
                            const std::string& csv, support::Json& doc, std::vector<wpg::Sample>& samples) {
  const preview::ExecutionGenerator generator(r, p);
  preview::Execution walk = generator.generate(steps);
  wpg::write_trajectory_csv(csv, r, walk.samples);
  doc = preview::execution_json(r, generator, steps, walk);
  doc["csv"] = csv;
  samples = std::move(walk.samples);
}

void add_sequence(CLI::App& wpg) {
  auto* cmd = wpg.add_subcommand("sequence", "sample a walk of transitions (STEPS.json) at 5 ms into TRAJ.csv");
  struct Options {
    RobotOption robot;
    std::string steps, output, generator = "halfstep";
    bool smooth = false, json = false, thesis_form = false;
    preview::ExecutionParameters preview;
  };
  auto o = std::make_shared<Options>();
  o->robot.add(*cmd);
  cmd->add_option("steps", o->steps, "STEPS.json")->required();
  cmd->add_option("--generator", o->generator,
                  "halfstep: the half-steps of §4.2.1 (raw, or --smooth); preview: the CoM of the whole walk by "
                  "preview control (docs/wpg.md \"Speed\")")
      ->capture_default_str();
  cmd->add_flag("--thesis-form", o->thesis_form,
                "half-steps of the thesis's form (cubic ZMP shift, CoM velocity not zero at the ends) instead of at rest");
  cmd->add_option("-o,--output", o->output, "TRAJ.csv to write (TRAJ.json beside it)")->required();
  cmd->add_flag("--smooth", o->smooth, "set the overlaps by the dichotomy of §4.2.2");
  cmd->add_option("--single-support", o->preview.timing.single_support, "preview: a swing's duration (s)")
      ->capture_default_str();
  cmd->add_option("--double-support", o->preview.timing.double_support, "preview: a ZMP shift's duration (s)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print TRAJ.json on stdout");
  cmd->callback([o] {
    const bool preview = o->generator == "preview";
    if (!preview && o->generator != "halfstep")
      throw InputError("--generator", "expected halfstep or preview, got '" + o->generator + "'");
    if (preview && (o->smooth || o->thesis_form))
      throw InputError("--generator", "preview takes neither --smooth nor --thesis-form (they are the half-steps')");
    const preview::ExecutionTiming& T = o->preview.timing;
    if (!(T.single_support >= 2 * T.rise && T.single_support <= 5))
      throw InputError("--single-support", "must lie in [" + std::to_string(2 * T.rise) + ", 5] s");
    if (!(T.double_support > 0 && T.double_support <= 5)) throw InputError("--double-support", "must lie in (0, 5] s");
    const std::filesystem::path json_path = support::beside(o->output, ".json");
    support::ensure_outputs_writable({{"-o", o->output}, {"-o's TRAJ.json", json_path}});
    const robot::Robot r = o->robot.load();
    const wpg::StepsFile steps = wpg::read_steps_file(o->steps);
    const robot::SelfCollision collision(r);
    std::vector<wpg::Sample> samples;
    support::Json doc;
    double duration = 0;
    std::size_t pieces = 0;
    if (preview) {
      write_preview_sequence(r, steps, o->preview, o->output, doc, samples);
      duration = doc["duration_s"].get<double>(), pieces = steps.steps.size();
    } else {
      const wpg::BoundarySolve form = o->thesis_form ? wpg::BoundarySolve::closed_form : wpg::BoundarySolve::at_rest;
      wpg::Sequence seq = wpg::make_walk(r, steps.first_support, steps.steps, form, steps.swing_heights);
      if (o->smooth) wpg::smooth(r, seq, wpg::kinematic_check(r, collision));
      samples = wpg::sample(r, seq, r.gait.sample_dt);
      bool reachable = true;
      for (const auto& s : samples) reachable = reachable && s.reachable;
      wpg::write_trajectory_csv(o->output, r, samples);
      doc = wpg::trajectory_json(r, steps, seq, o->smooth, samples.size(), reachable);
      doc["generator"] = "halfstep";
      doc["csv"] = o->output;
      doc["com_boundary"] = o->thesis_form ? "thesis" : "at_rest";
      doc["seconds_per_step"] = seq.duration() / static_cast<double>(steps.steps.size());
      duration = seq.duration(), pieces = seq.size();
    }
    const wpg::MotionReport checks = wpg::check_motion(r, collision, samples, steps.first_support, steps.steps);
    doc["checks"] = checks.to_json(r);
    support::write_file_atomic(json_path, doc.dump(1) + "\n");
    if (o->json) return print_json(doc);
    bool reachable = true;
    for (const auto& s : samples) reachable = reachable && s.reachable;
    std::cout << (preview ? std::to_string(pieces) + " steps (preview)" : std::to_string(pieces) + " half-steps") << ", "
              << samples.size() << " samples, duration " << duration << " s ("
              << duration / static_cast<double>(steps.steps.size()) << " s a step), checks "
              << (checks.passes(r) ? "pass" : "FAIL") << " -> " << o->output << ", " << json_path.string()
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
