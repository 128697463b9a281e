// footlab plan continuous: the continuous footstep planner of Ch. 6 (planners/continuous,
// docs/continuous.md) on an ENV.json scene; footlab plan continuous-model: Φ's parameters and
// the hybrid bounding box of the robot file, re-measured and verified by sampling.
#include <cmath>
#include <iostream>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "planners/continuous/box_sizing.hpp"
#include "planners/continuous/plan_scene.hpp"
#include "planners/continuous/render.hpp"
#include "planners/scene/box_collision.hpp"
#include "planners/wpg/trajectory_io.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"

namespace footlab::experiments {

namespace {

namespace pc = planners::continuous;
namespace robot = planners::robot;

std::string extension_of(const std::string& path) { return std::filesystem::path(path).extension().string(); }

void add_continuous(CLI::App& plan) {
  auto* cmd = plan.add_subcommand("continuous", "the continuous planner of Ch. 6: OMPL on Φ's space, Algorithm 4, smoothing");
  struct Options {
    std::string env, output, svg, traj, planner = "rrtconnect", robot = robot::default_robot_path().string();
    double time_limit = 5, resolution = pc::PhaseOneOptions{}.resolution, range = pc::PhaseOneOptions{}.range,
           playback_speed = 100;
    std::uint64_t seed = kDefaultSeed;
    bool json = false, smooth = false, simplify = false, realtime = false, phi_steps_only = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("env", o->env, "ENV.json")->required();
  cmd->add_option("--planner", o->planner, "OMPL planner: rrtconnect, kpiece, prm, sbl, rrt, bkpiece, lbkpiece, est, "
                                           "lazyprm, rrtstar, prmstar, lazyprmstar, bitstar, informedrrtstar")
      ->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit, "phase 1 budget (s)")->capture_default_str();
  cmd->add_option("--resolution", o->resolution, "OMPL's state validity checking resolution (fraction of the extent)")
      ->capture_default_str();
  CLI::Option* range = cmd->add_option("--range", o->range, "the planner's range: longest motion of one extension (m); default Φ's radius r for rrt, rrtconnect, rrtstar, informedrrtstar, OMPL's for the others");
  cmd->add_flag("--simplify", o->simplify, "simplify the continuous path with OMPL before phase 2");
  cmd->add_flag("--phi-steps-only", o->phi_steps_only,
                "phase 2 places Algorithm 4's steps only (both feet in Φ's parts), not the longer steps beyond Φ that f_sigma admits");
  add_seed_flag(*cmd, o->seed);
  cmd->add_flag("--json", o->json, "print PLAN.json on stdout");
  cmd->add_option("-o,--output", o->output, "PLAN.json to write");
  cmd->add_option("--svg", o->svg, "PLAN.svg (or .png): boxes, the swept shape of Φ, footprints");
  cmd->add_flag("--smooth", o->smooth, "phase 3: smooth the steps online (builder and executor threads, §6.8)");
  cmd->add_option("--traj", o->traj, "TRAJ.csv: the walking motion (raw ∩-shaped steps, or smoothed with --smooth)");
  cmd->add_option("--playback-speed", o->playback_speed, "the executor thread plays the motion this many times faster than real time")
      ->capture_default_str();
  cmd->add_flag("--realtime", o->realtime,
                "phases 2-3 as two threads on the wall clock, the executor really playing the motion (default: a simulated "
                "clock, the builder's CPU time)");
  cmd->add_option("--robot", o->robot, "Robot file (YAML) with its \"continuous\" section")->capture_default_str();
  cmd->callback([o, range] {
    pc::ScenePlanRequest request;
    request.phase_one.planner = o->planner;
    request.phase_one.time_limit = o->time_limit;
    request.phase_one.resolution = o->resolution;
    request.phase_one.range = o->range;
    request.phase_one.simplify = o->simplify;
    request.range_given = range->count() > 0;
    request.phi_steps_only = o->phi_steps_only;
    request.motion = !o->traj.empty();
    request.smooth = o->smooth;
    request.playback_speed = o->playback_speed;
    request.realtime = o->realtime;
    request.seed = o->seed;
    pc::check_scene_plan_request(request);
    if (!o->svg.empty() && extension_of(o->svg) != ".svg" && extension_of(o->svg) != ".png")
      throw InputError("--svg", "expected a .svg or .png file");
    if (o->smooth && o->traj.empty()) throw InputError("--smooth", "needs --traj (the smoothed motion is written there)");
    support::ensure_outputs_writable({{"-o", o->output}, {"--svg", o->svg}, {"--traj", o->traj}});
    const robot::Robot r = robot::load_robot(o->robot);
    const pc::ContinuousModel model = pc::load_continuous_model(o->robot);
    const planners::scene::Scene scene = planners::scene::read_scene(o->env, r);
    request.robot = &r;
    request.model = &model;
    request.scene = &scene;
    pc::ScenePlanAnswer answer = pc::plan_scene(request);
    const pc::ContinuousResult& result = answer.result;
    support::Json& doc = answer.doc;
    if (!answer.samples.empty()) {
      planners::wpg::write_trajectory_csv(o->traj, answer.raw, answer.samples);
      doc["traj"] = {{"csv", o->traj}, {"smoothed", o->smooth}, {"samples", answer.samples.size()}};
    }
    if (!o->output.empty()) support::write_file_atomic(o->output, doc.dump(1) + "\n");
    if (!o->svg.empty()) pc::render_plan(o->svg, scene, r, model, result);
    if (o->json) return print_json(doc);
    std::cout << (result.plan.found ? "found" : "not found") << ": " << result.plan.steps.size() << " steps ("
              << result.steps.count(pc::StepSource::beyond_phi) << " beyond Φ), phase 1 "
              << result.phase_one.time_s << " s (" << result.phase_one.status << ", " << result.phase_one.path.size()
              << " states), phase 2" << (o->smooth ? "+3" : "") << " " << result.phase_two_s << " s";
    if (result.online && o->smooth) std::cout << ", first step ready after " << result.online->first_step_ready_s << " s";
    if (!result.steps.failure.empty()) std::cout << " [" << result.steps.failure << "]";
    std::cout << "\n";
  });
}

void add_model(CLI::App& plan) {
  auto* cmd = plan.add_subcommand("continuous-model", "re-measure the hybrid bounding box and verify Φ's parameters by f_sigma");
  struct Options {
    std::string robot = robot::default_robot_path().string(), svg;
    std::size_t pairs = 500;
    int jobs = 1;
    std::uint64_t seed = kDefaultSeed;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--pairs", o->pairs, "admitted pairs of feet sampled (two transitions each)")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "threads")->capture_default_str();
  cmd->add_option("--svg", o->svg, "draw the hybrid bounding box (SVG or PNG)");
  cmd->add_option("--robot", o->robot, "Robot file (YAML) with its \"continuous\" section")->capture_default_str();
  add_seed_flag(*cmd, o->seed);
  cmd->callback([o] {
    if (o->pairs == 0) throw InputError("--pairs", "must be positive");
    if (!o->svg.empty() && extension_of(o->svg) != ".svg" && extension_of(o->svg) != ".png")
      throw InputError("--svg", "expected a .svg or .png file");
    const robot::Robot r = robot::load_robot(o->robot);
    const pc::ContinuousModel m = pc::load_continuous_model(o->robot);
    if (!o->svg.empty()) pc::render_model(o->svg, r, m, m.phi.delta_max);
    const pc::BoxMeasurement b = pc::measure_boxes(r, m, o->pairs, o->seed, o->jobs);
    const pc::PairVerification v = pc::verify_pairs(r, m, o->pairs, o->seed, o->jobs, true);
    support::Json doc = {{"robot", o->robot}, {"seed", o->seed}, {"measured", b.to_json()}, {"verification", v.to_json()}};
    doc["recorded_holds_measured"] = pc::box_holds(m.lower, b.lower) && pc::box_holds(m.upper, b.upper);
    doc["raw_lift_fraction"] = pc::raw_lift_fraction(m);
    print_json(doc);
  });
}

}  // namespace

void add_plan_continuous_commands(CLI::App& root) {
  CLI::App* plan = nullptr;
  for (CLI::App* sub : root.get_subcommands({}))
    if (sub->get_name() == "plan") plan = sub;
  if (!plan) {
    plan = root.add_subcommand("plan", "footstep planners on ENV.json scenes");
    plan->require_subcommand(1);
  }
  add_continuous(*plan);
  add_model(*plan);
}

}  // namespace footlab::experiments
