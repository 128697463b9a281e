#pragma once
// `footlab plan discrete` as one call, shared by the CLI and the Python module: the flags'
// checks (InputError naming the CLI's flags), the transition model (of SWEPT.bin, of a
// MODEL.json, or every kept pair of the gait's swing heights), the lower-leg test, the
// SimpleSetup, one solve, and the swings lowered when asked.
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include "planners/discrete/distance_field.hpp"
#include "planners/discrete/simple_setup.hpp"

namespace footlab::planners::discrete {

struct PlanRequest {
  const robot::Robot* robot = nullptr;
  const scene::Scene* scene = nullptr;
  std::string planner = "rrt";
  std::filesystem::path swept, model;   // empty: none
  std::string collision;                // empty: points with swept volumes, direct without
  std::string heuristic = "distance-field";
  double time_limit = 30, point_spacing = 0.1, path_factor = kDefaultPathFactor;
  std::uint64_t iterations = 0;         // 0: no limit
  std::uint64_t seed = 0;
  int jobs = 1;
  bool shorten = true;                  // false: the thesis's stop rule (--no-shorten)
  double turn_weight = ShorteningOptions{}.turn_weight;  // --turn-weight (0: no straightening)
  bool lower_swings = false;            // lower each swing of the plan (plan_motion.hpp)
  bool distance_field = false;          // keep the distance field of A*/ARA* in the answer
  SearchOptions search;                 // cell sizes (the heuristic is `heuristic`'s)
  const std::atomic<bool>* stop = nullptr;  // set from another thread: solve() returns (timeout)
};

// The flags' checks alone (plan_request makes them too): the CLI makes them before it reads files,
// the numbers' first (check_plan_numbers), then those of the motion flags, then the rest.
void check_plan_numbers(const PlanRequest& request);
void check_plan_request(const PlanRequest& request);

struct PlanAnswer {
  SolveResult result;                    // result.plan with its swings lowered when asked
  TransitionModel model;                 // the transitions planned with
  std::size_t lowered = 0;               // swings lowered
  std::string lower_leg_mode;            // of the checker that planned
  std::shared_ptr<const DistanceField> field;  // with request.distance_field
};

PlanAnswer plan_request(const PlanRequest& request);

}  // namespace footlab::planners::discrete
