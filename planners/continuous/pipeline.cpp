#include "planners/continuous/pipeline.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

namespace footlab::planners::continuous {

namespace {
constexpr double kDeg = std::numbers::pi / 180;

ValidityOptions with_margin(double m) {
  ValidityOptions v;
  v.margin = m;
  return v;
}
}  // namespace

Checkers::Checkers(const ContinuousModel& model, const Obstacles& o, const robot::Robot& robot)
    : planning(model, o, with_margin(model.planning_margin)),
      construction(model, o, with_margin(model.construction_margin)),
      beyond_phi(raw_step_robot(robot, model), construction) {}

StepsOptions Checkers::steps_beyond_phi(StepsOptions options) const {
  options.beyond_phi = &beyond_phi;
  return options;
}

Obstacles obstacles_of(const scene::Scene& s) {
  Obstacles o;
  o.xmin = s.bounds.xmin, o.xmax = s.bounds.xmax, o.ymin = s.bounds.ymin, o.ymax = s.bounds.ymax;
  for (const scene::Box& b : s.boxes) o.boxes.push_back({b.centre, b.size, b.yaw_deg * kDeg});
  for (const scene::Hole& h : s.holes) {
    std::vector<Vec2> poly;
    for (const Eigen::Vector2d& v : h.vertices) poly.push_back({v.x(), v.y()});
    o.holes.push_back(std::move(poly));
  }
  return o;
}

GoalDisk goal_of(const scene::Scene& s) { return {{s.goal.x, s.goal.y}, s.goal.radius}; }

Footprint start_of(const scene::Scene& s) {
  return {s.start.foot, {{s.start.x, s.start.y}, s.start.theta_deg * kDeg}, 0};
}

scene::Footprint to_scene(const Footprint& f) { return {f.foot, f.pose.p.x, f.pose.p.y, f.pose.theta / kDeg}; }

ContinuousResult plan_continuous(const Checkers& c, const scene::Scene& s, const ContinuousOptions& options,
                                 const robot::Robot* raw, const wpg::TrajectoryCheck* check) {
  ContinuousResult r;
  r.plan.planner = "continuous-" + options.phase_one.planner;
  r.plan.seed = options.seed;
  r.plan.first_support = s.start.foot;
  const Footprint start = start_of(s);
  r.start = start_config(c.planning, start.pose, start.foot);
  if (!r.start) {
    r.phase_one.status = "Invalid start";
    r.plan.footprints = {to_scene(start)};
    return r;
  }
  r.phase_one = plan_phase_one(c.planning, *r.start, goal_of(s), options.phase_one);
  r.plan.time_s = r.phase_one.time_s + r.phase_one.simplify_s;
  r.plan.collision_checks = r.phase_one.validity_checks;
  if (!r.phase_one.found) {
    r.plan.footprints = {to_scene(start)};
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const PathFunction path(c.construction.model(), r.phase_one.path);
  const StepsOptions steps = options.beyond_phi ? c.steps_beyond_phi(options.steps) : options.steps;
  if (options.online) {
    r.online = run_online(*raw, c.construction, path, goal_of(s), start, *check, options.online_options, steps);
    r.steps.footprints = r.online->footprints;
    r.steps.complete = r.online->complete;
    r.steps.failure = r.online->failure;
    r.steps.replaced_phi_steps = r.online->replaced_phi_steps;
  } else {
    r.steps = set_all_steps(c.construction, path, goal_of(s), start, steps);
  }
  r.phase_two_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.plan.time_s += r.phase_two_s;
  for (const Footprint& f : r.steps.footprints) r.plan.footprints.push_back(to_scene(f));
  for (std::size_t k = 1; k < r.plan.footprints.size(); ++k)
    r.plan.steps.push_back(scene::step_between(r.plan.footprints[k - 1], r.plan.footprints[k]));
  r.plan.found = r.steps.complete;
  if (r.plan.found) r.plan.cost = static_cast<double>(r.plan.steps.size());
  return r;
}

support::Json continuous_plan_json(const ContinuousResult& r, const ContinuousModel& m) {
  support::Json j = scene::plan_to_json(r.plan);
  support::Json path = support::Json::array();
  for (const PhiConfig& c : r.phase_one.path) path.push_back({c.c.x, c.c.y, c.theta / kDeg, c.delta});
  j["continuous_path"] = path;
  j["phase_times_s"] = {{"phase1", r.phase_one.time_s}, {"simplify", r.phase_one.simplify_s}, {"phase2", r.phase_two_s}};
  j["ompl_status"] = r.phase_one.status;
  j["range"] = r.phase_one.range ? support::Json(*r.phase_one.range) : support::Json(nullptr);
  j["validity_checks"] = r.phase_one.validity_checks;
  if (!r.steps.failure.empty()) j["phase2_failure"] = r.steps.failure;
  j["step_sources"] = {{"phi", r.steps.count(StepSource::phi)}, {"beyond_phi", r.steps.count(StepSource::beyond_phi)},
                       {"phi_replaced", r.steps.replaced_phi_steps}};
  if (r.online) {
    support::Json steps = support::Json::array();
    for (const OnlineStep& s : r.online->steps)
      steps.push_back({{"build_s", s.build_s}, {"duration_s", s.duration_s}, {"ready_at_s", s.ready_at_s}, {"needed_at_s", s.needed_at_s}});
    j["online"] = {{"first_step_ready_s", r.online->first_step_ready_s},
                   {"all_ready_in_time", r.online->all_ready_in_time},
                   {"raw_duration_s", r.online->raw_duration_s},
                   {"final_duration_s", r.online->final_duration_s},
                   {"steps", steps}};
  }
  j["model"] = {{"robot", m.source},
                {"phi", {{"r", m.phi.r}, {"h", m.phi.h}, {"delta_max", m.phi.delta_max}, {"yaw_tolerance_deg", m.phi.yaw_tolerance / kDeg}}},
                {"h_m", m.h_m},
                {"margins", {{"planning", m.planning_margin}, {"construction", m.construction_margin}}}};
  return j;
}

}  // namespace footlab::planners::continuous
