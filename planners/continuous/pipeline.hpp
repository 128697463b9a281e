#pragma once
// The continuous planner on an ENV.json scene (planners/scene): phase 1 (OMPL, planning
// margin), phase 2 (Algorithm 4, construction margin), and the answer as the PLAN.json of every
// footstep planner with the continuous path and the phase times added.
#include <cstdint>
#include <optional>

#include "planners/continuous/long_steps.hpp"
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
  bool beyond_phi = true;  // phase 2 also tries steps beyond Φ (long_steps.hpp)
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

// The two validity checkers of §6.7.2 on the scene's obstacles, and the test of steps beyond Φ
// (the raw-step robot of `robot`, the construction checker's obstacles).
struct Checkers {
  Validity planning, construction;
  StepFeasibility beyond_phi;
  Checkers(const ContinuousModel& model, const Obstacles& obstacles, const robot::Robot& robot = robot::default_robot());
  // Phase 2's options with the steps beyond Φ of these obstacles.
  StepsOptions steps_beyond_phi(StepsOptions options = {}) const;
};

// With options.online, `raw` is the raw-step robot (raw_step_robot) and `check` the smoothing's
// trajectory check (motion.hpp's body_check).
ContinuousResult plan_continuous(const Checkers& checkers, const scene::Scene& scene, const ContinuousOptions& options,
                                 const robot::Robot* raw = nullptr, const wpg::TrajectoryCheck* check = nullptr);

// PLAN.json of planners/scene plus "continuous_path" ([[x, y, theta_deg, delta], ...]),
// "phase_times_s" {"phase1", "simplify", "phase2"}, "ompl_status", "validity_checks", "model",
// "step_sources" {"phi", "beyond_phi", "phi_replaced"}: the footprints each test of phase 2 admitted,
// and the steps of Φ replaced because their raw transition was not executable.
support::Json continuous_plan_json(const ContinuousResult& result, const ContinuousModel& model);

// OMPL draws every random number from one process-wide generator seeded once (ompl::RNG):
// call before the first planner is made; later calls keep the first seed (OMPL warns).
void seed_ompl(std::uint64_t seed);

}  // namespace footlab::planners::continuous
