// footlab plan discrete: the discrete footstep planners of Ch. 5 on a scene (ENV.json), with the
// plan (PLAN.json), its picture and its motion, raw or smoothed (§5.3.2).
#include <cstdio>
#include <iostream>

#include "experiments/cli_common.hpp"
#include "experiments/cli_group.hpp"
#include "experiments/commands.hpp"
#include "experiments/discrete_motion.hpp"
#include "planners/discrete/distance_field_render.hpp"
#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/plan_request.hpp"
#include "planners/scene/render.hpp"
#include "support/error.hpp"
#include "support/output_paths.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

namespace {

using namespace planners;

void add_discrete(CLI::App& plan) {
  auto* cmd = plan.add_subcommand("discrete", "RRT variant (Algorithm 3), its global-nearest-neighbour variant, A*, ARA*");
  struct Options {
    std::string env, planner = "rrt", swept, collision, model, output, svg, field_svg, traj, generator = "halfstep",
                heuristic = "distance-field";
    std::string robot = robot::default_robot_path().string();
    double time_limit = 30, point_spacing = 0.1, path_factor = discrete::kDefaultPathFactor, smooth_budget = 60,
           turn_weight = discrete::ShorteningOptions{}.turn_weight;
    std::uint64_t iterations = 0, seed = kDefaultSeed;
    int jobs = support::hardware_jobs();
    bool json = false, smooth = false, lower_swings = false, no_shorten = false, dynamic_filter = false;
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
  cmd->add_option("--turn-weight", o->turn_weight,
                  "RRT's shortening: steps a radian of the feet's turn costs when it straightens the plan (0: not "
                  "straightened; docs/discrete.md)")
      ->capture_default_str();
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
  cmd->add_flag("--dynamic-filter", o->dynamic_filter,
                "move the waist of --traj's motion so that the multibody ZMP follows the pendulum's (kept if the "
                "motion stays clear of the scene)");
  cmd->add_flag("--lower-swings", o->lower_swings,
                "lower each swing to the lowest height at which the real bodies stay clear of the boxes");
  cmd->add_option("--smooth-budget", o->smooth_budget, "anytime budget of the smoothing (s)")->capture_default_str();
  cmd->add_option("--traj", o->traj, "TRAJ.csv of the plan's motion (TRAJ.json beside it)");
  cmd->add_option("--generator", o->generator,
                  "the motion of --traj: halfstep (the half-steps of §4.2.1, raw or --smooth) or preview (the CoM of "
                  "the whole walk by preview control, docs/wpg.md \"Speed\")")
      ->capture_default_str();
  cmd->callback([o] {
    discrete::PlanRequest request;
    request.planner = o->planner;
    request.swept = o->swept;
    request.model = o->model;
    request.collision = o->collision;
    request.heuristic = o->heuristic;
    request.time_limit = o->time_limit;
    request.point_spacing = o->point_spacing;
    request.path_factor = o->path_factor;
    request.iterations = o->iterations;
    request.seed = o->seed;
    request.jobs = o->jobs;
    request.shorten = !o->no_shorten;
    request.turn_weight = o->turn_weight;
    request.lower_swings = o->lower_swings;
    request.distance_field = !o->field_svg.empty();
    request.search = o->search;
    DiscreteMotionOptions motion_options;
    motion_options.generator = o->generator;
    motion_options.smooth = o->smooth;
    motion_options.smooth_budget = o->smooth_budget;
    motion_options.dynamic_filter = o->dynamic_filter;
    discrete::check_plan_numbers(request);
    if (o->smooth && o->traj.empty()) throw InputError("--smooth", "needs --traj");
    if (o->dynamic_filter && o->traj.empty()) throw InputError("--dynamic-filter", "needs --traj");
    check_discrete_motion_options(motion_options);
    discrete::check_plan_request(request);
    support::ensure_outputs_writable({{"-o", o->output}, {"--svg", o->svg}, {"--field-svg", o->field_svg}, {"--traj", o->traj},
                                      {"--traj's TRAJ.json", support::beside(o->traj, ".json")}});
    const robot::Robot robot = robot::load_robot(o->robot);
    const scene::Scene scene = scene::read_scene(o->env, robot);
    request.robot = &robot;
    request.scene = &scene;
    const discrete::PlanAnswer answer = discrete::plan_request(request);
    const discrete::SolveResult& r = answer.result;
    const scene::Plan& plan = r.plan;
    if (!o->output.empty()) scene::write_plan(o->output, plan);
    if (!o->svg.empty()) scene::render_scene(o->svg, scene, robot, &plan);
    if (!o->field_svg.empty()) discrete::render_distance_field(o->field_svg, scene, robot, *answer.field, &plan);
    std::string motion;
    if (!o->traj.empty() && plan.found) {
      const DiscreteMotion m = discrete_motion(robot, scene, plan, motion_options);
      if (m.clear) discrete::write_motion(o->traj, robot, scene, m.samples, m.doc);
      motion = m.summary;
    } else if (!o->traj.empty()) {
      motion = "no plan: no motion written";
    }
    if (o->json) return print_json(scene::plan_to_json(plan));
    std::printf("%s: %s, %s in %.3f s, %llu collision checks (%s), %llu states, %llu iterations\n", plan.planner.c_str(),
                discrete::to_string(r.status),
                plan.found ? (std::to_string(plan.steps.size()) + " steps").c_str() : "not found", plan.time_s,
                static_cast<unsigned long long>(plan.collision_checks), answer.lower_leg_mode.c_str(),
                static_cast<unsigned long long>(plan.tree_nodes), static_cast<unsigned long long>(r.iterations));
    std::printf("rejected transitions: %llu by the sole, %llu by the upper body, %llu by the lower legs\n",
                static_cast<unsigned long long>(r.counts.sole_rejections),
                static_cast<unsigned long long>(r.counts.upper_body_rejections),
                static_cast<unsigned long long>(r.counts.lower_leg_rejections));
    if (o->lower_swings) std::printf("%zu swings lowered\n", answer.lowered);
    if (!motion.empty()) std::printf("%s\n", motion.c_str());
  });
}

}  // namespace

void add_plan_commands(CLI::App& root) {
  add_discrete(command_group(root, "plan", "footstep planners on a scene (ENV.json)"));
}

}  // namespace footlab::experiments
