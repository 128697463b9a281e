// footlab replan: real-time replanning while walking (§5.4), in simulation: the executor plays
// the motion every 5 ms from a buffer while the planner repairs it when the scene changes.
#include <cstdio>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "planners/replanning/replan_run.hpp"
#include "planners/replanning/run_files.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

void add_replan_commands(CLI::App& root) {
  using namespace planners;
  auto* cmd = root.add_subcommand("replan", "replanning while walking (§5.4): SCENARIO.json -> RUN.csv, RUN.json");
  struct Options {
    std::string scenario, output, svg, html;
    std::string robot = robot::default_robot_path().string();
    std::uint64_t seed = kDefaultSeed;
    bool realtime = false, json = false;
    int jobs = support::hardware_jobs();
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("scenario", o->scenario, "SCENARIO.json (docs/formats-scene.md)")->required();
  cmd->add_flag("--realtime", o->realtime, "wall clock: the planner thread really races the 5 ms controller");
  add_seed_flag(*cmd, o->seed);
  cmd->add_flag("--json", o->json, "print RUN.json");
  cmd->add_option("-o,--output", o->output, "RUN.csv of the executed samples (RUN.json beside it)")->required();
  cmd->add_option("--svg", o->svg, "picture of the run (.svg or .png)");
  cmd->add_option("--html", o->html, "self-contained replay with a time slider, and RUN.3d.html beside it: the 3D view");
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML)")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "threads for the transition model and the sweeps (the run does not depend on it)")
      ->capture_default_str();
  cmd->callback([o] {
    const std::filesystem::path json = support::beside(o->output, ".json");
    support::ensure_outputs_writable(
        {{"-o", o->output}, {"-o's RUN.json", json}, {"--svg", o->svg}, {"--html", o->html}});
    const robot::Robot robot = robot::load_robot(o->robot);
    const replanning::Scenario scenario = replanning::read_scenario(o->scenario, robot);
    replanning::RunOptions options;
    options.realtime = o->realtime;
    options.seed = o->seed;
    const replanning::ReplanRun replan = replanning::replan(robot, scenario, options, o->jobs);
    const replanning::Run& run = replan.run;
    const support::Json& doc = replan.doc;
    const auto& hits = replan.hits;
    replanning::write_run_csv(o->output, robot, run, scenario);
    support::write_file_atomic(json, doc.dump(1) + "\n");
    if (!o->svg.empty()) replanning::write_run_svg(o->svg, robot, run, scenario);
    if (!o->html.empty()) {
      const std::filesystem::path view = replanning::run_view_path(o->html);
      replanning::write_run_view(view, robot, run, scenario);
      replanning::write_run_html(o->html, robot, run, scenario, view.filename().string());
    }
    if (o->json) return print_json(doc);
    std::printf("%s: %s, %zu steps executed in %.2f s (%s clock)\n", scenario.scene.name.c_str(),
                run.reached_goal ? "goal reached" : "goal NOT reached", run.final_motion.steps.size(), run.duration_s,
                o->realtime ? "wall" : "simulated");
    if (!hits.empty())
      std::printf("  audit: %zu%s executed samples meet a box, the first at %.3f s (%s)\n", hits.size(),
                  hits.size() >= 100 ? " or more" : "", hits[0].t, robot::link_name(hits[0].link));
    for (const auto& r : run.events) {
      std::printf("  event at %.2f s (%s): ", r.t, replanning::to_string(r.kind));
      if (!r.detected_t) std::printf("the motion stays free\n");
      else
        std::printf("collision seen at %.3f s, %s%s", *r.detected_t, r.repair.c_str(),
                    r.ready_t ? "" : " (not applied)\n");
      if (r.detected_t && r.ready_t)
        std::printf(" in the buffer at %.3f s, from step %zu (%zu after the current one): %zu steps -> %zu\n", *r.ready_t,
                    r.first_step, r.steps_after_current.value_or(0), r.replaced_steps, r.new_steps);
    }
  });
}

}  // namespace footlab::experiments
