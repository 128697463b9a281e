#pragma once
// `footlab plan discrete` as one call, shared by the CLI and the Python module: the flags'
// checks (InputError naming the CLI's flags), the transition model (of SWEPT.bin, of a
// MODEL.json, or computed), the lower-leg test, the SimpleSetup and one solve.
#include <atomic>
#include <filesystem>
#include <string>

#include "planners/discrete/simple_setup.hpp"

namespace footlab::planners::discrete {

struct PlanRequest {
  const robot::Robot* robot = nullptr;
  const scene::Scene* scene = nullptr;
  std::string planner = "rrt";
  std::filesystem::path swept, model;  // empty: none
  std::string collision;               // empty: points with swept volumes, direct without
  double time_limit = 30, point_spacing = 0.1, path_factor = kDefaultPathFactor;
  std::uint64_t iterations = 0;        // 0: no limit
  std::uint64_t seed = 0;
  int jobs = 1;
  SearchOptions search;
  const std::atomic<bool>* stop = nullptr;  // set from another thread: solve() returns (timeout)
};

struct PlanAnswer {
  SolveResult result;
  std::string lower_leg_mode;  // of the checker that planned
};

PlanAnswer plan_request(const PlanRequest& request);

}  // namespace footlab::planners::discrete
