#pragma once
// The loop of §5.4: a controller that plays the motion sample by sample every 5 ms from a buffer,
// and an asynchronous planner told of every event, which hands repaired motions to the buffer.
// Two clocks: the simulated one (default), where a planner job takes the time the cost model
// charges for its counted work, so that a run is reproducible; and the wall clock (--realtime),
// where the planner runs on its own thread and really races the controller.
#include <optional>
#include <string>
#include <vector>

#include "planners/replanning/replanner.hpp"

namespace footlab::planners::replanning {

struct EventRecord {
  double t = 0;
  Event::Kind kind = Event::Kind::move_box;
  std::optional<double> detected_t;  // when the planner saw that the motion collides / misses the goal
  std::optional<double> ready_t;     // when the repaired motion was in the buffer
  std::optional<std::size_t> steps_after_current;  // first step replaced - step executing at t
  std::string repair;                // "", "goal", "rejoin", "resmooth", "stop", "too late"
  std::size_t first_step = 0, replaced_steps = 0, new_steps = 0;
  double splice_t = 0;
  Work work;  // of the check and the repair
};

// A hand-over to the buffer (repairs and idle-time smoothing).
struct Splice {
  double t = 0, ready_t = 0;
  std::string kind;
  std::size_t event = 0;  // the event record it answers (repairs)
};

struct RunOptions {
  bool realtime = false;
  std::uint64_t seed = 0;
  CostModel cost;
  double max_time_s = 600;  // of walking, a safeguard
};

struct Run {
  bool planned = false;       // an initial plan was found
  bool reached_goal = false;  // the last landing is in the goal as it is at the end
  std::vector<wpg::Sample> executed;      // every 5 ms
  std::vector<std::size_t> events_applied;  // per executed sample: events applied at its time
  Motion final_motion;                    // what was executed, whole
  std::vector<EventRecord> events;
  std::vector<Splice> splices;
  Work initial_work;
  Work idle_work;  // improving and smoothing when no event waits
  double duration_s = 0;
};

// Runs `scenario` with the repair planner of `base` (its robot, model and lower-leg model).
Run run_scenario(const Scenario& scenario, const discrete::SimpleSetup& base, const RunOptions& options);

}  // namespace footlab::planners::replanning
