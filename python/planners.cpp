// footlab.planners: the footstep planners on ENV.json scenes, as `footlab plan discrete`,
// `footlab plan continuous` and `footlab replan`, returning their PLAN.json / RUN.json as
// dicts. The planners run without the GIL, and Ctrl-C (KeyboardInterrupt) stops them through
// their termination condition (python/release.hpp).
#include <pybind11/stl.h>

#include "experiments/cli_common.hpp"
#include "planners/continuous/plan_scene.hpp"
#include "experiments/discrete_motion.hpp"
#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/plan_request.hpp"
#include "planners/replanning/replan_run.hpp"
#include "planners/robot/robot_model.hpp"
#include "python/bindings.hpp"
#include "python/release.hpp"
#include "python/wpg_types.hpp"
#include "support/error.hpp"
#include "support/parallel.hpp"

namespace footlab::python {

namespace discrete = planners::discrete;
namespace continuous = planners::continuous;
namespace replanning = planners::replanning;
namespace scene = planners::scene;
namespace robot = planners::robot;

namespace {

scene::Scene load_scene(py::handle env, const robot::Robot& r) {
  if (is_path(env)) return scene::read_scene(to_path(env), r);
  const Document doc = read_document(env, "env");
  return scene::scene_from_json(doc.json, doc.where, r);
}

scene::Plan load_plan(py::handle plan) {
  if (is_path(plan)) return scene::read_plan(to_path(plan));
  const Document doc = read_document(plan, "plan");
  return scene::plan_from_json(doc.json, doc.where);
}

std::filesystem::path optional_path(py::handle value) { return value.is_none() ? std::filesystem::path() : to_path(value); }

}  // namespace

void bind_planners(py::module_& m) {
  m.def("plan_discrete", [](py::handle env, const std::string& planner, std::uint64_t seed, double time_limit,
                            std::uint64_t iterations, py::handle swept, const std::string& collision, py::handle model,
                            const std::string& heuristic, double point_spacing, double path_factor, bool no_shorten,
                            double cell_xy, double cell_theta, bool lower_swings, int jobs, py::handle robot) {
          discrete::PlanRequest q;
          q.planner = planner;
          q.seed = seed;
          q.time_limit = time_limit;
          q.iterations = iterations;
          q.swept = optional_path(swept);
          q.collision = collision;
          q.model = optional_path(model);
          q.heuristic = heuristic;
          q.point_spacing = point_spacing;
          q.path_factor = path_factor;
          q.shorten = !no_shorten;
          q.search.cell_xy = cell_xy;
          q.search.cell_theta_deg = cell_theta;
          q.lower_swings = lower_swings;
          q.jobs = jobs;
          discrete::check_plan_request(q);
          const robot::Robot r = load_robot(robot);
          const scene::Scene s = load_scene(env, r);
          q.robot = &r;
          q.scene = &s;
          const discrete::PlanAnswer a = interruptible([&](const std::atomic<bool>& stop) {
            q.stop = &stop;
            return discrete::plan_request(q);
          });
          return to_python(scene::plan_to_json(a.result.plan));
        },
        py::arg("env"), py::kw_only(), py::arg("planner") = "rrt", py::arg("seed") = experiments::kDefaultSeed,
        py::arg("time_limit") = 30.0, py::arg("iterations") = 0, py::arg("swept") = py::none(),
        py::arg("collision") = "", py::arg("model") = py::none(), py::arg("heuristic") = "distance-field",
        py::arg("point_spacing") = 0.1, py::arg("path_factor") = discrete::kDefaultPathFactor,
        py::arg("no_shorten") = false, py::arg("cell_xy") = discrete::SearchOptions{}.cell_xy,
        py::arg("cell_theta") = discrete::SearchOptions{}.cell_theta_deg, py::arg("lower_swings") = false,
        py::arg("jobs") = support::hardware_jobs(), py::arg("robot") = py::none(),
        "A discrete plan (rrt, rrt-global, astar, arastar) of an ENV.json scene (dict or path): the PLAN.json of "
        "`footlab plan discrete --json`");

  m.def("plan_motion", [](py::handle env, py::handle plan, const std::string& generator, bool smooth,
                          double smooth_budget, py::handle robot) {
          experiments::DiscreteMotionOptions options;
          options.generator = generator;
          options.smooth = smooth;
          options.smooth_budget = smooth_budget;
          experiments::check_discrete_motion_options(options);
          const robot::Robot r = load_robot(robot);
          const scene::Scene s = load_scene(env, r);
          const scene::Plan p = load_plan(plan);
          const experiments::DiscreteMotion motion =
              without_gil([&] { return experiments::discrete_motion(r, s, p, options); });
          if (!motion.clear) {
            py::dict out;
            out["scene_clear"] = false;
            out["summary"] = motion.summary;
            return out;
          }
          py::dict out = trajectory_dict(r, motion.samples, discrete::in_scene_frame(motion.doc, s), discrete::walk_frame(s));
          out["summary"] = motion.summary;
          return out;
        },
        py::arg("env"), py::arg("plan"), py::kw_only(), py::arg("generator") = "halfstep", py::arg("smooth") = false,
        py::arg("smooth_budget") = 60.0, py::arg("robot") = py::none(),
        "The walking motion of a discrete plan, as `footlab plan discrete --traj`: the half-steps (§4.2.1), raw or "
        "smoothed (§5.3.2), or generator=\"preview\" (kept only when clear of the scene); TRAJ.json's fields with "
        "TRAJ.csv's columns as arrays, in the scene's frame, and the CLI's summary line");

  m.def("plan_continuous", [](py::handle env, const std::string& planner, std::uint64_t seed, double time_limit,
                              double resolution, py::handle range, bool simplify, bool phi_steps_only, bool motion,
                              bool smooth, bool realtime, double playback_speed, py::handle robot) {
          continuous::ScenePlanRequest q;
          q.phase_one.planner = planner;
          q.phase_one.time_limit = time_limit;
          q.phase_one.resolution = resolution;
          q.range_given = !range.is_none();
          if (q.range_given) q.phase_one.range = range.cast<double>();
          q.phase_one.simplify = simplify;
          q.phi_steps_only = phi_steps_only;
          q.motion = motion || smooth;
          q.smooth = smooth;
          q.realtime = realtime;
          q.playback_speed = playback_speed;
          q.seed = seed;
          continuous::check_scene_plan_request(q);
          const std::filesystem::path robot_file = robot.is_none() ? robot::default_robot_path() : to_path(robot);
          const robot::Robot r = load_robot(robot);
          const continuous::ContinuousModel model = continuous::load_continuous_model(robot_file);
          const scene::Scene s = load_scene(env, r);
          q.robot = &r;
          q.model = &model;
          q.scene = &s;
          const continuous::ScenePlanAnswer a = interruptible([&](const std::atomic<bool>& stop) {
            q.phase_one.stop = &stop;
            return continuous::plan_scene(q);
          });
          py::dict plan = to_python(a.doc);
          if (!a.samples.empty()) {
            const support::Json traj = {{"smoothed", smooth}, {"samples", a.samples.size()}};
            plan["motion"] = trajectory_dict(a.raw, a.samples, traj);
          }
          return plan;
        },
        py::arg("env"), py::kw_only(), py::arg("planner") = "rrtconnect", py::arg("seed") = experiments::kDefaultSeed,
        py::arg("time_limit") = 5.0, py::arg("resolution") = continuous::PhaseOneOptions{}.resolution,
        py::arg("range") = py::none(), py::arg("simplify") = false, py::arg("phi_steps_only") = false,
        py::arg("motion") = false, py::arg("smooth") = false, py::arg("realtime") = false,
        py::arg("playback_speed") = 100.0, py::arg("robot") = py::none(),
        "The continuous planner of Ch. 6 on an ENV.json scene: the PLAN.json of `footlab plan continuous --json`; "
        "motion=True (or smooth=True) adds the walking motion's TRAJ.csv columns under \"motion\"");

  m.def("replan", [](py::handle scenario, std::uint64_t seed, bool realtime, int jobs, py::handle robot) {
          const robot::Robot r = load_robot(robot);
          const replanning::Scenario sc = [&] {
            if (is_path(scenario)) return replanning::read_scenario(to_path(scenario), r);
            const Document doc = read_document(scenario, "scenario");
            return replanning::scenario_from_json(doc.json, doc.where, r);
          }();
          replanning::RunOptions options;
          options.realtime = realtime;
          options.seed = seed;
          const replanning::ReplanRun run = without_gil([&] { return replanning::replan(r, sc, options, jobs); });
          return to_python(run.doc);
        },
        py::arg("scenario"), py::kw_only(), py::arg("seed") = experiments::kDefaultSeed, py::arg("realtime") = false,
        py::arg("jobs") = support::hardware_jobs(), py::arg("robot") = py::none(),
        "Replanning while walking (§5.4) on a SCENARIO.json (dict or path): the RUN.json of `footlab replan`");
}

}  // namespace footlab::python
