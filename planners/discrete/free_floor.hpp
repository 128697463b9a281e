#pragma once
// The planners' A* (search.hpp, the thesis's A* with the RRT's stop bound) on an empty floor,
// from the left foot at the origin facing x, one goal disk per query: the planners' side of the
// comparison of claim hrp2-as-2cm (automata/claims_hrp2.hpp), on the robot's real transitions.
#include <vector>

#include "planners/discrete/planner.hpp"
#include "planners/discrete/transition_model.hpp"

namespace footlab::planners::discrete {

struct FreeFloorGoal {
  double x = 0, y = 0, radius = 0;
};
struct FreeFloorPlan {
  bool found = false;
  Status status = Status::timeout;
  std::size_t steps = 0;
  double seconds = 0;
  double end_x = 0, end_y = 0;  // the last footprint's sole centre
};

// One plan per goal, in order, each within `max_iterations` A* expansions (the answer does not
// depend on the machine's load) and `time_limit_s` as a safety net; the floor extends 1 m
// beyond the farthest goal. Goals are planned on `jobs` threads (each plan single-threaded).
std::vector<FreeFloorPlan> plan_on_free_floor(const robot::Robot& robot, const TransitionModel& model,
                                              const std::vector<FreeFloorGoal>& goals, std::uint64_t max_iterations,
                                              double time_limit_s, int jobs);

}  // namespace footlab::planners::discrete
