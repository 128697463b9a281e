#include "planners/discrete/plan_request.hpp"

#include <algorithm>
#include <cmath>

#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "support/error.hpp"

namespace footlab::planners::discrete {

namespace {

std::string collision_name(const PlanRequest& o) {
  return o.collision.empty() ? (o.swept.empty() ? "direct" : "points") : o.collision;
}

}  // namespace

void check_plan_numbers(const PlanRequest& o) {
  if (!(o.time_limit > 0)) throw InputError("--time-limit", "must be positive");
  if (!(o.point_spacing > 0)) throw InputError("--point-spacing", "must be positive");
  if (!(o.path_factor >= 1)) throw InputError("--path-factor", "must be at least 1");
  if (!(o.turn_weight >= 0) || !std::isfinite(o.turn_weight)) throw InputError("--turn-weight", "must be 0 or more");
  if (!(o.search.cell_xy > 0) || !(o.search.cell_theta_deg > 0)) throw InputError("--cell-xy", "cells must be positive");
}

void check_plan_request(const PlanRequest& o) {
  check_plan_numbers(o);
  parse_heuristic(o.heuristic, "--heuristic");
  if (std::find(kPlannerNames.begin(), kPlannerNames.end(), o.planner) == kPlannerNames.end())
    throw InputError("--planner", "unknown planner '" + o.planner + "' (rrt, rrt-global, astar, arastar)");
  const std::string collision = collision_name(o);
  const CollisionMode mode = parse_collision_mode(collision, "--collision");
  if (mode != CollisionMode::direct && o.swept.empty()) throw InputError("--collision", collision + " needs --swept");
}

PlanAnswer plan_request(const PlanRequest& o) {
  check_plan_request(o);
  const CollisionMode mode = parse_collision_mode(collision_name(o), "--collision");
  const robot::Robot& robot = *o.robot;
  std::shared_ptr<const SweptVolumes> volumes;
  PlanAnswer answer;
  TransitionModel& model = answer.model;
  if (!o.swept.empty()) {
    volumes = std::make_shared<SweptVolumes>(SweptVolumes::load(o.swept));
    model = model_of(*volumes);
    if (!o.model.empty() && read_swing_model(o.model, robot).size() != model.size())
      throw InputError("--model", "not the transitions of " + o.swept.string());
  } else {
    // Every kept pair of the gait's swing heights: the planner chooses a high swing per step.
    model = o.model.empty() ? default_swing_model(robot, o.jobs) : read_swing_model(o.model, robot);
  }
  LowerLegModel legs = mode == CollisionMode::direct ? LowerLegModel::direct(robot, model, o.jobs)
                       : mode == CollisionMode::points ? LowerLegModel::approximate(volumes)
                                                       : LowerLegModel::mesh(volumes);
  const SimpleSetup setup(robot, *o.scene, model, legs, o.point_spacing, o.jobs);
  Termination termination;
  termination.time_limit_s = o.time_limit;
  if (o.iterations > 0) termination.max_iterations = o.iterations;
  termination.stop = o.stop;
  PlannerSettings settings;
  settings.path_factor = o.path_factor;
  settings.shorten = o.shorten;
  settings.turn_weight = o.turn_weight;
  settings.search = o.search;
  settings.search.heuristic = parse_heuristic(o.heuristic, "--heuristic");
  answer.result = setup.solve(o.planner, o.seed, termination, settings);
  if (o.lower_swings) answer.lowered = lower_swings(robot, *o.scene, model, answer.result.plan);
  answer.lower_leg_mode = setup.make_checker()->lower_leg_mode();
  if (o.distance_field) answer.field = setup.distance_field();
  return answer;
}

}  // namespace footlab::planners::discrete
