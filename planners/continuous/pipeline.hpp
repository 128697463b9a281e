#pragma once
// The continuous planner on an ENV.json scene (planners/scene): phase 1 (OMPL, planning
// margin), phase 2 (Algorithm 4, construction margin), and the answer as the PLAN.json of every
// footstep planner with the continuous path and the phase times added.
#include <cstdint>
#include <optional>

#include "planners/continuous/online.hpp"
#include "planners/continuous/phase_one.hpp"
#include "planners/scene/plan.hpp"

namespace footlab::planners::continuous {

Obstacles obstacles_of(const scene::Scene& scene);
GoalDisk goal_of(const scene::Scene& scene);
Footprint start_of(const scene::Scene& scene);
scene::Footprint to_scene(const Footprint& f);

struct ContinuousOptions {
  PhaseOneOptions phase_one;
  StepsOptions steps;
  std::uint64_t seed = 1;
  // Phases 2 and 3 by the builder and executor threads of online.hpp (the raw ∩-shaped
  // motion, smoothed with online.smooth) instead of phase 2 alone.
  bool online = false;
  OnlineOptions online_options;
};

struct ContinuousResult {
  std::optional<PhiConfig> start;  // none: no valid Φ holds the start's support foot
  PhaseOneResult phase_one;
  StepsResult steps;
  double phase_two_s = 0;          // phase 2 alone, or phases 2 + 3 online
  std::optional<OnlineResult> online;
  scene::Plan plan;                // found = phase 1 found and phase 2 completed
};

// The two validity checkers of §6.7.2 on the scene's obstacles.
struct Checkers {
  Validity planning, construction;
  Checkers(const ContinuousModel& model, const Obstacles& obstacles);
};

// With options.online, `raw` is the raw-step robot (raw_step_robot) and `check` the smoothing's
// trajectory check (motion.hpp's body_check).
ContinuousResult plan_continuous(const Checkers& checkers, const scene::Scene& scene, const ContinuousOptions& options,
                                 const robot::Robot* raw = nullptr, const wpg::TrajectoryCheck* check = nullptr);

// PLAN.json of planners/scene plus "continuous_path" ([[x, y, theta_deg, delta], ...]),
// "phase_times_s" {"phase1", "simplify", "phase2"}, "ompl_status", "validity_checks", "model".
support::Json continuous_plan_json(const ContinuousResult& result, const ContinuousModel& model);

// OMPL draws every random number from one process-wide generator seeded once (ompl::RNG):
// call before the first planner is made; later calls keep the first seed (OMPL warns).
void seed_ompl(std::uint64_t seed);

}  // namespace footlab::planners::continuous
