// footlab plan discrete: the discrete footstep planners of Ch. 5 on a scene (ENV.json), with the
// plan (PLAN.json), its picture and its motion, raw or smoothed (§5.3.2).
#include <cstdio>
#include <optional>
#include <iostream>

#include "experiments/cli_common.hpp"
#include "experiments/cli_group.hpp"
#include "experiments/commands.hpp"
#include "planners/discrete/distance_field_render.hpp"
#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/simple_setup.hpp"
#include "planners/preview/trajectory_io.hpp"
#include "planners/wpg/motion_report.hpp"
#include "planners/scene/render.hpp"
#include "support/error.hpp"
#include "support/output_paths.hpp"
#include "support/text.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

namespace {

using namespace planners;

// The plan's motion by the execution generator (planners/preview/execution.hpp), checked body
// by body against the scene's boxes and holes and for IK, joint limits and self-collision before
// it is written; the summary line.
std::string write_preview_motion(const robot::Robot& robot, const scene::Scene& scene, const scene::Plan& plan,
                                 const std::string& traj) {
  const wpg::StepsFile steps = discrete::steps_file(robot, plan);
  const preview::ExecutionGenerator generator(robot);
  const preview::Execution walk = generator.generate(steps);
  const robot::SelfCollision self(robot);
  const scene::RobotBoxCollision boxes(robot, scene);
  const std::optional<double> clash = discrete::first_collision(robot, scene, boxes, walk.samples, &self);
  const wpg::MotionReport checks = wpg::check_motion(robot, self, walk.samples, steps.first_support, steps.steps);
  char text[400];
  if (clash) {
    // Whether the plan's own motion, the half-steps the planner's transitions stand for, is clear.
    const wpg::Sequence raw = discrete::plan_walk(robot, plan);
    const std::optional<double> raw_clash =
        discrete::first_collision(robot, scene, boxes, wpg::sample(robot, raw, robot.gait.sample_dt), &self);
    std::string half_steps = "clear";
    if (raw_clash) {
      std::size_t h = 0;
      while (h + 1 < raw.size() && raw.start(h + 1) <= *raw_clash) ++h;
      half_steps = "meets it too, at t = " + support::format_measured(*raw_clash) + " s (transition " +
                   std::to_string(std::min(h / 2 + 1, steps.steps.size())) + ")";
    }
    const std::size_t k = preview::step_at(walk.timeline, *clash);
    std::snprintf(text, sizeof text,
                  "preview motion: meets the scene at t = %.3f s (%s %zu of %zu, swing height %.2f m): not written; the "
                  "plan's half-step motion %s",
                  *clash, k < steps.steps.size() ? "step" : "final rise after step", k < steps.steps.size() ? k + 1 : k,
                  steps.steps.size(), preview::swing_height(robot, steps, std::min(k, steps.steps.size())),
                  half_steps.c_str());
    return text;
  }
  support::Json doc = preview::execution_json(robot, generator, steps, walk);
  doc["checks"] = checks.to_json(robot);
  doc["scene_clear"] = true;
  discrete::write_motion(traj, robot, scene, walk.samples, doc);
  std::snprintf(text, sizeof text, "preview motion, execution %.2f s (%.2f s a step), clear of the scene, checks %s",
                walk.duration, walk.seconds_per_step(steps.steps.size()), checks.passes(robot) ? "pass" : "FAIL");
  return text;
}

void add_discrete(CLI::App& plan) {
  auto* cmd = plan.add_subcommand("discrete", "RRT variant (Algorithm 3), its global-nearest-neighbour variant, A*, ARA*");
  struct Options {
    std::string env, planner = "rrt", swept, collision, model, output, svg, field_svg, traj, generator = "halfstep",
                heuristic = "distance-field";
    std::string robot = robot::default_robot_path().string();
    double time_limit = 30, point_spacing = 0.1, path_factor = discrete::kDefaultPathFactor, smooth_budget = 60;
    std::uint64_t iterations = 0, seed = kDefaultSeed;
    int jobs = support::hardware_jobs();
    bool json = false, smooth = false, lower_swings = false, no_shorten = false;
    discrete::SearchOptions search;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("env", o->env, "ENV.json (docs/formats-scene.md)")->required();
  cmd->add_option("--planner", o->planner, "rrt, rrt-global, astar or arastar")->capture_default_str();
  cmd->add_option("--swept", o->swept, "SWEPT.bin of `footlab swept build` (the transitions and their swept volumes)");
  cmd->add_option("--collision", o->collision,
                  "lower legs: points (swept-volume approximation at the obstacle points), mesh (swept meshes "
                  "against the boxes, FCL) - both need --swept - or direct (distance to the bodies at every "
                  "sample); default: points with --swept, direct without");
  cmd->add_option("--model", o->model, "MODEL.json of `footlab wpg transitions` (default: computed; with --swept: the volumes')");
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML)")->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit, "planning budget (s)")->capture_default_str();
  cmd->add_option("--iterations", o->iterations,
                  "iteration budget (0: none): RRT extensions, or A*/ARA* expansions (the same plan on any machine)")
      ->capture_default_str();
  add_seed_flag(*cmd, o->seed);
  cmd->add_option("--point-spacing", o->point_spacing, "spacing of the obstacle points on the boxes (m)")
      ->capture_default_str();
  cmd->add_option("--path-factor", o->path_factor, "with --no-shorten, the stop rule: steps <= ceil(factor * distance / reach)")
      ->capture_default_str();
  cmd->add_flag("--no-shorten", o->no_shorten,
                "RRT: the thesis's stop rule (--path-factor) instead of stopping at the first plan and shortening it");
  cmd->add_option("--cell-xy", o->search.cell_xy, "A*/ARA* lattice cell in x and y (m)")->capture_default_str();
  cmd->add_option("--heuristic", o->heuristic,
                  "A*/ARA* cost-to-go: euclidean (the thesis's distance / reach) or distance-field (around the "
                  "obstacles a sole cannot cross, docs/discrete.md)")
      ->capture_default_str();
  cmd->add_option("--cell-theta", o->search.cell_theta_deg, "A*/ARA* lattice cell in theta (degrees)")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "threads for the model and the sweeps (the plan does not depend on it)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print PLAN.json");
  cmd->add_option("-o,--output", o->output, "PLAN.json to write");
  cmd->add_option("--svg", o->svg, "picture of the plan (.svg or .png)");
  cmd->add_option("--field-svg", o->field_svg, "picture of the distance field of A*/ARA* with the plan (.svg or .png)");
  cmd->add_flag("--smooth", o->smooth, "smooth the motion (§5.3.2) before writing --traj");
  cmd->add_flag("--lower-swings", o->lower_swings,
                "lower each swing to the lowest height at which the real bodies stay clear of the boxes");
  cmd->add_option("--smooth-budget", o->smooth_budget, "anytime budget of the smoothing (s)")->capture_default_str();
  cmd->add_option("--traj", o->traj, "TRAJ.csv of the plan's motion (TRAJ.json beside it)");
  cmd->add_option("--generator", o->generator,
                  "the motion of --traj: halfstep (the half-steps of §4.2.1, raw or --smooth) or preview (the CoM of "
                  "the whole walk by preview control, docs/wpg.md \"Speed\")")
      ->capture_default_str();
  cmd->callback([o] {
    if (!(o->time_limit > 0)) throw InputError("--time-limit", "must be positive");
    if (!(o->point_spacing > 0)) throw InputError("--point-spacing", "must be positive");
    if (!(o->path_factor >= 1)) throw InputError("--path-factor", "must be at least 1");
    if (!(o->search.cell_xy > 0) || !(o->search.cell_theta_deg > 0)) throw InputError("--cell-xy", "cells must be positive");
    if (o->smooth && o->traj.empty()) throw InputError("--smooth", "needs --traj");
    const bool preview = o->generator == "preview";
    if (!preview && o->generator != "halfstep")
      throw InputError("--generator", "expected halfstep or preview, got '" + o->generator + "'");
    if (preview && o->smooth) throw InputError("--generator", "preview does not take --smooth (the half-steps' smoothing)");
    o->search.heuristic = discrete::parse_heuristic(o->heuristic, "--heuristic");
    if (std::find(discrete::kPlannerNames.begin(), discrete::kPlannerNames.end(), o->planner) ==
        discrete::kPlannerNames.end())
      throw InputError("--planner", "unknown planner '" + o->planner + "' (rrt, rrt-global, astar, arastar)");
    const std::string collision = o->collision.empty() ? (o->swept.empty() ? "direct" : "points") : o->collision;
    const discrete::CollisionMode mode = discrete::parse_collision_mode(collision, "--collision");
    if (mode != discrete::CollisionMode::direct && o->swept.empty()) throw InputError("--collision", collision + " needs --swept");
    support::ensure_outputs_writable({{"-o", o->output}, {"--svg", o->svg}, {"--field-svg", o->field_svg}, {"--traj", o->traj},
                                      {"--traj's TRAJ.json", support::beside(o->traj, ".json")}});
    const robot::Robot robot = robot::load_robot(o->robot);
    const scene::Scene scene = scene::read_scene(o->env, robot);
    std::shared_ptr<const discrete::SweptVolumes> volumes;
    discrete::TransitionModel model;
    if (!o->swept.empty()) {
      volumes = std::make_shared<discrete::SweptVolumes>(discrete::SweptVolumes::load(o->swept));
      model = discrete::model_of(*volumes);
      if (!o->model.empty() && discrete::read_swing_model(o->model, robot).size() != model.size())
        throw InputError("--model", "not the transitions of " + o->swept);
    } else {
      // Every kept pair of the gait's swing heights: the planner chooses a high swing per step.
      model = o->model.empty() ? discrete::default_swing_model(robot, o->jobs)
                               : discrete::read_swing_model(o->model, robot);
    }
    discrete::LowerLegModel legs = mode == discrete::CollisionMode::direct ? discrete::LowerLegModel::direct(robot, model, o->jobs)
                                   : mode == discrete::CollisionMode::points ? discrete::LowerLegModel::approximate(volumes)
                                                                             : discrete::LowerLegModel::mesh(volumes);
    const discrete::SimpleSetup setup(robot, scene, model, legs, o->point_spacing, o->jobs);
    discrete::Termination termination;
    termination.time_limit_s = o->time_limit;
    if (o->iterations > 0) termination.max_iterations = o->iterations;
    discrete::PlannerSettings settings;
    settings.path_factor = o->path_factor;
    settings.shorten = !o->no_shorten;
    settings.search = o->search;
    const discrete::SolveResult r = setup.solve(o->planner, o->seed, termination, settings);
    scene::Plan plan = r.plan;
    const std::size_t lowered = o->lower_swings ? discrete::lower_swings(robot, scene, model, plan) : 0;
    if (!o->output.empty()) scene::write_plan(o->output, plan);
    if (!o->svg.empty()) scene::render_scene(o->svg, scene, robot, &plan);
    if (!o->field_svg.empty()) discrete::render_distance_field(o->field_svg, scene, robot, *setup.distance_field(), &plan);
    std::string motion;
    if (!o->traj.empty() && plan.found && preview) {
      motion = write_preview_motion(robot, scene, plan, o->traj);
    } else if (!o->traj.empty() && plan.found) {
      wpg::Sequence seq = discrete::plan_walk(robot, plan);
      char text[256];
      if (o->smooth) {
        const discrete::PlanSmoothing s = discrete::smooth_plan(robot, scene, seq, o->smooth_budget);
        std::snprintf(text, sizeof text, "smoothing %.2f s (%zu of %zu overlaps set%s); execution %.2f s (raw %.2f s)",
                      s.smoothing_time_s, s.overlaps_set, s.result.searches.size(), s.interrupted ? ", interrupted" : "",
                      s.smoothed_duration_s, s.raw_duration_s);
      } else {
        std::snprintf(text, sizeof text, "raw motion, execution %.2f s", seq.duration());
      }
      motion = text;
      discrete::write_motion(o->traj, robot, plan, scene, seq, o->smooth);
    } else if (!o->traj.empty()) {
      motion = "no plan: no motion written";
    }
    if (o->json) return print_json(scene::plan_to_json(plan));
    std::printf("%s: %s, %s in %.3f s, %llu collision checks (%s), %llu states, %llu iterations\n", plan.planner.c_str(),
                discrete::to_string(r.status),
                plan.found ? (std::to_string(plan.steps.size()) + " steps").c_str() : "not found", plan.time_s,
                static_cast<unsigned long long>(plan.collision_checks), setup.make_checker()->lower_leg_mode(),
                static_cast<unsigned long long>(plan.tree_nodes), static_cast<unsigned long long>(r.iterations));
    std::printf("rejected transitions: %llu by the sole, %llu by the upper body, %llu by the lower legs\n",
                static_cast<unsigned long long>(r.counts.sole_rejections),
                static_cast<unsigned long long>(r.counts.upper_body_rejections),
                static_cast<unsigned long long>(r.counts.lower_leg_rejections));
    if (o->lower_swings) std::printf("%zu swings lowered\n", lowered);
    if (!motion.empty()) std::printf("%s\n", motion.c_str());
  });
}

}  // namespace

void add_plan_commands(CLI::App& root) {
  add_discrete(command_group(root, "plan", "footstep planners on a scene (ENV.json)"));
}

}  // namespace footlab::experiments
