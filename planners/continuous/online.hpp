#pragma once
// Phases 2 and 3 online (§6.8): once the continuous path is known, a builder thread sets the
// next step (Algorithm 4), appends its raw ∩-shaped transition and smooths the overlaps that
// the new step fixes, while an executor thread plays the steps already final. Step k is final
// once the overlaps up to the one joining it to step k + 1 are set (later overlaps only shift
// later half-steps in time). The executor starts as soon as step 0 is final and then needs step
// k + 1 when it finishes playing step k; it plays `playback_speed` times faster than real time
// (a speed above 1 makes "ready before needed" a stricter test).
// The clock: simulated by default, as the replanner's (planners/replanning): the builder runs
// alone and its time is its thread's CPU time, and the executor's schedule is computed from the
// builder's times, so that checking the deadlines costs no waiting and the machine's load does
// not move them. With `realtime`, builder and executor are two threads on the wall clock, the
// executor really waiting for each step's end.
#include <vector>

#include "planners/continuous/motion.hpp"

namespace footlab::planners::continuous {

struct OnlineOptions {
  bool smooth = true;
  int max_evaluations = 8;      // per overlap (the dichotomy of §4.2.2)
  double playback_speed = 1;
  bool realtime = false;
};

struct OnlineStep {
  double build_s = 0;      // builder time spent on this step (Algorithm 4 + smoothing)
  double duration_s = 0;   // the step's duration in the final motion (real time)
  double ready_at_s = 0;   // time since the start (on the clock above) when it became final
  double needed_at_s = 0;  // time since the start when the executor wanted it
};

struct OnlineResult {
  std::vector<Footprint> footprints;
  bool complete = false;
  std::string failure;
  std::size_t replaced_phi_steps = 0;  // StepsResult's
  std::vector<OnlineStep> steps;  // one per transition
  double first_step_ready_s = 0;
  bool all_ready_in_time = true;
  double raw_duration_s = 0, final_duration_s = 0;
  wpg::Sequence motion;
};

OnlineResult run_online(const robot::Robot& raw, const Validity& construction, const PathFunction& path,
                        const GoalDisk& goal, const Footprint& start, const wpg::TrajectoryCheck& check,
                        const OnlineOptions& options, const StepsOptions& steps = {});

}  // namespace footlab::planners::continuous
