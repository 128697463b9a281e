#include "planners/wpg/gait_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/support_polygon.hpp"
#include "planners/wpg/transition_model.hpp"
#include "support/parallel.hpp"

namespace footlab::planners::wpg {

robot::Robot with_timing(const robot::Robot& robot, double T, double t1) {
  robot::Robot r = robot;
  const double share = robot.gait.min_shift_gap / (2 * robot.gait.t1);
  r.gait.T = T;
  r.gait.t1 = t1;
  r.gait.min_shift_gap = share * 2 * t1;
  return r;
}

GaitCost measure_gait_cost(const robot::Robot& robot, Side first_support, const std::vector<Placement>& walk, int jobs) {
  GaitCost c;
  c.T = robot.gait.T;
  c.t1 = robot.gait.t1;
  c.min_shift_gap = robot.gait.min_shift_gap;
  const robot::SelfCollision collision(robot);
  const Sequence raw = make_walk(robot, first_support, walk);
  Sequence smoothed = raw;
  const SmoothingResult s = smooth(robot, smoothed, kinematic_check(robot, collision));
  c.raw_duration = s.raw_duration;
  c.smoothed_duration = s.smoothed_duration;
  c.min_zmp_margin_walk = min_zmp_support_margin(robot, raw).min_margin;

  const TransitionGrid grid;
  const std::vector<TransitionVerdict> v = evaluate_grid(robot, grid, jobs, false);
  std::vector<double> margin(v.size(), std::numeric_limits<double>::infinity());
  support::parallel_for(v.size(), jobs, [&](std::size_t i) {
    if (v[i].kept) margin[i] = min_zmp_support_margin(robot, make_walk(robot, Side::left, {v[i].step})).min_margin;
  });
  c.grid = v.size();
  c.min_zmp_margin_kept = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].kept) continue;
    ++c.kept;
    c.min_zmp_margin_kept = std::min(c.min_zmp_margin_kept, margin[i]);
    c.kept_below_margin += margin[i] < robot.gait.zmp_margin;
  }
  const Sequence thesis = make_walk(robot, first_support, walk, BoundarySolve::closed_form);
  for (std::size_t k = 0; k < thesis.size(); ++k)
    for (const ComAxis* a : {&thesis.half_step(k).com_x(), &thesis.half_step(k).com_y()})
      c.thesis_boundary_velocity =
          std::max({c.thesis_boundary_velocity, std::abs(a->initial_velocity()), std::abs(a->final_velocity())});
  return c;
}

}  // namespace footlab::planners::wpg
