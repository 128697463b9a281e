#include "experiments/hrp2_sources.hpp"

#include <numbers>

#include "planners/discrete/free_floor.hpp"
#include "planners/robot/robot_model.hpp"
#include "planners/wpg/transition_model.hpp"

namespace footlab::experiments {

namespace {
namespace discrete = planners::discrete;

// The left-support rows of a MODEL.json, their first three numbers (yaw in radians).
// All at the robot's via_z, the height of the model's "left" rows.
discrete::TransitionModel left_model(const support::Json& model) {
  std::vector<planners::wpg::Placement> steps;
  for (const support::Json& row : model.at("left"))
    steps.push_back({row.at(0).get<double>(), row.at(1).get<double>(), row.at(2).get<double>() * std::numbers::pi / 180});
  return discrete::TransitionModel(std::move(steps), planners::robot::default_robot().gait.via_z);
}
}  // namespace

automata::Hrp2Sources hrp2_sources() {
  automata::Hrp2Sources s;
  s.model = [](const support::ClaimContext& ctx) {
    const planners::robot::Robot& robot = planners::robot::default_robot();
    const planners::wpg::TransitionGrid grid;
    return planners::wpg::model_json(robot, grid, planners::wpg::evaluate_grid(robot, grid, ctx.jobs, ctx.progress));
  };
  s.plan = [](const support::ClaimContext& ctx, const support::Json& model, const std::vector<automata::FloorQuery>& queries) {
    std::vector<discrete::FreeFloorGoal> goals;
    for (const automata::FloorQuery& q : queries) goals.push_back({q.x, q.y, q.radius});
    const std::vector<discrete::FreeFloorPlan> plans =
        discrete::plan_on_free_floor(planners::robot::default_robot(), left_model(model), goals,
                                     ctx.quick() ? 10'000 : 20'000, 120.0, ctx.jobs);
    std::vector<automata::FloorPlan> out;
    for (const discrete::FreeFloorPlan& p : plans)
      out.push_back({p.found, discrete::to_string(p.status), p.steps, p.seconds, p.end_x, p.end_y});
    return out;
  };
  return s;
}

}  // namespace footlab::experiments
