#include "planners/preview/footstep_plan.hpp"

#include <algorithm>

#include "support/error.hpp"

namespace footlab::planners::preview {

FootstepPlan plan_from_steps(const robot::Robot& robot, Side first_support, const std::vector<Placement>& steps) {
  FootstepPlan p;
  p.first_support = first_support;
  p.support_start = {0, 0, 0};
  p.swing_start = {0, robot::lateral_sign(robot::other(first_support)) * robot.gait.via_y, 0};
  p.steps = steps;
  return p;
}

namespace {
Eigen::Vector2d centre(const Placement& p) { return {p.x, p.y}; }
}  // namespace

Timeline make_timeline(const FootstepPlan& plan, const Timing& timing) {
  ensure(!plan.steps.empty(), "make_timeline: no steps");
  ensure(timing.single_support > 0 && timing.double_support > 0 && timing.initial_hold >= 0 && timing.final_hold >= 0,
         "make_timeline: durations must be positive");
  Timeline tl;
  double t = 0;
  auto add = [&](double duration, Phase p) {
    p.begin = t, p.end = t + duration;
    t = p.end;
    if (duration > 0) tl.phases.push_back(p);
  };
  Side support = plan.first_support;
  Placement stance = plan.support_start, swing = plan.swing_start;
  auto double_support = [&](Eigen::Vector2d from, Eigen::Vector2d to) {
    Phase p;
    p.support = support, p.support_pose = stance, p.swing_from = p.swing_to = swing;
    p.zmp_from = from, p.zmp_to = to;
    p.waist_from = p.waist_to = stance.yaw;
    return p;
  };
  const Eigen::Vector2d mid0 = 0.5 * (centre(stance) + centre(swing));
  add(timing.initial_hold, double_support(mid0, mid0));
  add(timing.double_support, double_support(mid0, centre(stance)));
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const Placement landing = wpg::compose(stance, plan.steps[k]);
    Phase ss;
    ss.single_support = true;
    ss.support = support, ss.support_pose = stance, ss.swing_from = swing, ss.swing_to = landing;
    ss.zmp_from = ss.zmp_to = centre(stance);
    ss.waist_from = stance.yaw, ss.waist_to = landing.yaw;  // §3.4.1: stable foot's -> landed foot's
    add(timing.single_support, ss);
    swing = landing;
    if (k + 1 < plan.steps.size()) {
      Phase ds = double_support(centre(stance), centre(landing));
      ds.waist_from = ds.waist_to = landing.yaw;
      add(timing.double_support, ds);
      std::swap(stance, swing);  // the landed foot becomes the support
      support = robot::other(support);
    } else {
      const Eigen::Vector2d mid = 0.5 * (centre(stance) + centre(landing));
      Phase ds = double_support(centre(stance), mid);
      ds.waist_from = ds.waist_to = landing.yaw;
      add(timing.double_support, ds);
      Phase hold = double_support(mid, mid);
      hold.waist_from = hold.waist_to = landing.yaw;
      add(timing.final_hold, hold);
    }
  }
  return tl;
}

const Phase& Timeline::at(double t) const {
  const auto it = std::upper_bound(phases.begin(), phases.end(), t, [](double v, const Phase& p) { return v < p.end; });
  return it == phases.end() ? phases.back() : *it;
}

Eigen::Vector2d Timeline::zmp_reference(double t) const {
  const Phase& p = at(t);
  const double u = std::clamp((t - p.begin) / (p.end - p.begin), 0.0, 1.0);
  return p.zmp_from + u * (p.zmp_to - p.zmp_from);
}

}  // namespace footlab::planners::preview
