#include "planners/discrete/free_floor.hpp"

#include <algorithm>
#include <cmath>

#include "planners/discrete/simple_setup.hpp"
#include "support/parallel.hpp"

namespace footlab::planners::discrete {

std::vector<FreeFloorPlan> plan_on_free_floor(const robot::Robot& robot, const TransitionModel& model,
                                              const std::vector<FreeFloorGoal>& goals, std::uint64_t max_iterations,
                                              double time_limit_s, int jobs) {
  std::vector<FreeFloorPlan> out(goals.size());
  if (goals.empty()) return out;
  double extent = 1;
  for (const FreeFloorGoal& g : goals) extent = std::max({extent, std::fabs(g.x) + 1, std::fabs(g.y) + 1});
  auto scene_of = [&](const FreeFloorGoal& g) {
    scene::Scene s;
    s.name = "free floor";
    s.bounds = {-extent, extent, -extent, extent};
    s.start = scene::Footprint{Side::left, 0, 0, 0};
    s.goal = scene::Goal{g.x, g.y, g.radius};
    return s;
  };
  const scene::Scene first = scene_of(goals[0]);
  const SimpleSetup base(robot, first, model, LowerLegModel::direct(robot, model, jobs), 0.1, jobs);
  Termination termination;
  termination.time_limit_s = time_limit_s;
  termination.max_iterations = max_iterations;
  support::parallel_for(goals.size(), jobs, [&](std::size_t i) {
    const scene::Scene scene = scene_of(goals[i]);
    const SimpleSetup setup(base, scene);
    const SolveResult r = setup.solve("astar", i, termination);
    FreeFloorPlan& p = out[i];
    p.found = r.plan.found;
    p.status = r.status;
    p.steps = r.plan.steps.size();
    p.seconds = r.plan.time_s;
    if (!r.plan.footprints.empty()) {
      p.end_x = r.plan.footprints.back().x;
      p.end_y = r.plan.footprints.back().y;
    }
  });
  return out;
}

}  // namespace footlab::planners::discrete
