#pragma once
// What a choice of the half-step timing (T, t1; t2 = T - t1) costs (docs/wpg.md, "The gait"):
// the raw and smoothed durations of a walk, the transitions kept on the grid of §5.1.1, the
// ZMP's margin in the support polygon, and the boundary velocities of the thesis's form.
#include <vector>

#include "planners/wpg/half_step.hpp"
#include "support/json.hpp"

namespace footlab::planners::wpg {

struct GaitCost {
  double T = 0, t1 = 0, min_shift_gap = 0;
  double raw_duration = 0, smoothed_duration = 0;  // of the walk, at rest (s)
  std::size_t kept = 0, grid = 0;                  // transitions kept (§5.1.1 criterion)
  double min_zmp_margin_walk = 0;                  // raw walk (m)
  double min_zmp_margin_kept = 0;                  // over the kept transitions, raw (m)
  std::size_t kept_below_margin = 0;               // kept transitions with less than zmp_margin
  double thesis_boundary_velocity = 0;             // largest |x'(0)|, |x'(T)| of the thesis's form on the walk
  double speedup() const { return raw_duration / smoothed_duration; }
};

// `robot` with its gait's T and t1 replaced; the min ZMP-shift gap scales with t1 (the same share
// of the unsmoothed single support 2 t1 as in `robot`).
robot::Robot with_timing(const robot::Robot& robot, double T, double t1);
GaitCost measure_gait_cost(const robot::Robot& robot, Side first_support, const std::vector<Placement>& walk, int jobs);

}  // namespace footlab::planners::wpg
