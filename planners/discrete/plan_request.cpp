#include "planners/discrete/plan_request.hpp"

#include <algorithm>

#include "support/error.hpp"

namespace footlab::planners::discrete {

PlanAnswer plan_request(const PlanRequest& o) {
  if (!(o.time_limit > 0)) throw InputError("--time-limit", "must be positive");
  if (!(o.point_spacing > 0)) throw InputError("--point-spacing", "must be positive");
  if (!(o.path_factor >= 1)) throw InputError("--path-factor", "must be at least 1");
  if (!(o.search.cell_xy > 0) || !(o.search.cell_theta_deg > 0)) throw InputError("--cell-xy", "cells must be positive");
  if (std::find(kPlannerNames.begin(), kPlannerNames.end(), o.planner) == kPlannerNames.end())
    throw InputError("--planner", "unknown planner '" + o.planner + "' (rrt, rrt-global, astar, arastar)");
  const std::string collision = o.collision.empty() ? (o.swept.empty() ? "direct" : "points") : o.collision;
  const CollisionMode mode = parse_collision_mode(collision, "--collision");
  if (mode != CollisionMode::direct && o.swept.empty()) throw InputError("--collision", collision + " needs --swept");
  const robot::Robot& robot = *o.robot;
  std::shared_ptr<const SweptVolumes> volumes;
  TransitionModel model;
  if (!o.swept.empty()) {
    volumes = std::make_shared<SweptVolumes>(SweptVolumes::load(o.swept));
    model = model_of(*volumes);
    if (!o.model.empty() && read_transition_model(o.model).size() != model.size())
      throw InputError("--model", "not the transitions of " + o.swept.string());
  } else {
    model.left = o.model.empty() ? default_transition_model(robot, o.jobs) : read_transition_model(o.model);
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
  settings.search = o.search;
  PlanAnswer answer;
  answer.result = setup.solve(o.planner, o.seed, termination, settings);
  answer.lower_leg_mode = setup.make_checker()->lower_leg_mode();
  return answer;
}

}  // namespace footlab::planners::discrete
