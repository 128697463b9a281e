#pragma once
// `footlab plan continuous` as one call, shared by the CLI and the Python module: the flags'
// checks (InputError naming the CLI's flags), phases 1 and 2 (or 2 and 3 online, with the raw
// ∩-shaped motion smoothed or not), PLAN.json and the samples of the walking motion.
#include <atomic>
#include <string>
#include <vector>

#include "planners/continuous/model.hpp"
#include "planners/continuous/pipeline.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::continuous {

struct ScenePlanRequest {
  const robot::Robot* robot = nullptr;
  const ContinuousModel* model = nullptr;
  const scene::Scene* scene = nullptr;
  PhaseOneOptions phase_one;    // planner, time_limit, resolution, range, simplify, stop
  bool range_given = false;     // phase_one.range was given (then it must be a positive length)
  bool phi_steps_only = false;  // phase 2 places Algorithm 4's steps only (no steps beyond Φ)
  bool motion = false;          // phases 2 and 3 online, the walking motion sampled
  bool smooth = false;          // phase 3 smooths the motion
  bool realtime = false;        // phases 2-3 on the wall clock (default: the simulated clock)
  double playback_speed = 100;
  std::uint64_t seed = 1;
};

struct ScenePlanAnswer {
  ContinuousResult result;
  support::Json doc;                  // PLAN.json (continuous_plan_json)
  robot::Robot raw;                   // the raw-step robot the motion was sampled on
  std::vector<wpg::Sample> samples;   // the motion's, empty without one
};

// The flags' checks alone (plan_scene makes them too): the CLI makes them before it reads files.
void check_scene_plan_request(const ScenePlanRequest& request);

ScenePlanAnswer plan_scene(const ScenePlanRequest& request);

}  // namespace footlab::planners::continuous
