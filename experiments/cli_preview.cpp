// footlab wpg preview: the preview-control walking pattern generator (Kajita et al. 2003), added
// to the `wpg` command group of cli_wpg.cpp.
#include <iostream>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "planners/preview/comparison.hpp"
#include "planners/preview/trajectory_io.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"

namespace footlab::experiments {

void add_preview_commands(CLI::App& root) {
  using namespace planners;
  CLI::App* wpg = root.get_subcommand("wpg");
  auto* cmd = wpg->add_subcommand("preview", "preview-control walk (Kajita 2003) of STEPS.json at 5 ms into TRAJ.csv");
  struct Options {
    std::string robot = robot::default_robot_path().string(), steps, output, plot;
    preview::PreviewParameters p;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML)")->capture_default_str();
  cmd->add_option("steps", o->steps, "STEPS.json (as for wpg sequence)")->required();
  cmd->add_option("-o,--output", o->output, "TRAJ.csv to write (TRAJ.json beside it)")->required();
  cmd->add_option("--horizon", o->p.weights.horizon, "preview horizon (s)")->capture_default_str();
  cmd->add_option("--single-support", o->p.timing.single_support, "single-support duration (s)")->capture_default_str();
  cmd->add_option("--double-support", o->p.timing.double_support, "double-support duration (s)")->capture_default_str();
  cmd->add_option("--plot", o->plot,
                  "also plot CoM and ZMP beside the smoothed half-step walk of the same steps (FIG.svg|png: y; FIG_x: x)");
  cmd->add_flag("--json", o->json, "print TRAJ.json on stdout");
  cmd->callback([o] {
    if (!(o->p.weights.horizon >= o->p.dt && o->p.weights.horizon <= 10))
      throw InputError("--horizon", "must lie in [dt, 10] s");
    if (!(o->p.timing.single_support > 0.05 && o->p.timing.single_support <= 5))
      throw InputError("--single-support", "must lie in (0.05, 5] s");
    if (!(o->p.timing.double_support > 0 && o->p.timing.double_support <= 5))
      throw InputError("--double-support", "must lie in (0, 5] s");
    const std::filesystem::path json_path = support::beside(o->output, ".json"), plot_y = o->plot;
    const std::filesystem::path plot_x =
        o->plot.empty() ? "" : plot_y.parent_path() / (plot_y.stem().string() + "_x" + plot_y.extension().string());
    support::ensure_outputs_writable(
        {{"-o", o->output}, {"-o's TRAJ.json", json_path}, {"--plot", plot_y}, {"--plot's FIG_x", plot_x}});
    const robot::Robot r = robot::load_robot(o->robot);
    const wpg::StepsFile steps = wpg::read_steps_file(o->steps);
    const preview::PreviewGenerator generator(r, o->p);
    const preview::PreviewWalk walk = generator.generate(preview::plan_from_steps(r, steps.first_support, steps.steps));
    preview::write_trajectory_csv(o->output, r, walk);
    support::Json doc = preview::trajectory_json(r, generator, steps, walk);
    doc["csv"] = o->output;
    support::write_file_atomic(json_path, doc.dump(1) + "\n");
    if (!o->plot.empty()) {
      preview::plot_generators(r, steps, 1, plot_y);
      preview::plot_generators(r, steps, 0, plot_x);
    }
    if (o->json) return print_json(doc);
    std::cout << steps.steps.size() << " steps, " << walk.samples.size() << " samples, duration "
              << walk.timeline.duration() << " s, max |ZMP - reference| "
              << doc["zmp_tracking_error_m"]["max"].get<double>() << " m -> " << o->output << ", " << json_path.string()
              << (walk.all_reachable ? "" : "  (warning: IK failed at some samples; their joint angles are 0)") << "\n";
  });
}

}  // namespace footlab::experiments
