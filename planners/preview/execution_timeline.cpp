#include "planners/preview/execution_timeline.hpp"

#include <algorithm>
#include <cmath>

#include "planners/wpg/profile.hpp"
#include "support/error.hpp"

namespace footlab::planners::preview {

double swing_height(const robot::Robot& robot, const wpg::StepsFile& steps, std::size_t k) {
  return k < steps.swing_heights.size() ? steps.swing_heights[k] : robot.gait.via_z;
}

Placement via_point(const robot::Robot& robot, Side support, const Placement& support_pose) {
  return wpg::compose(support_pose, {0, robot::lateral_sign(robot::other(support)) * robot.gait.via_y, 0});
}

namespace {
Eigen::Vector2d centre(const Placement& p) { return {p.x, p.y}; }

// F's profile peaks at B' = 9/4 (§4.3.2): a ramp over d in s seconds peaks at (9/4) d / s.
constexpr double kPeakSpeed = 2.25;

// The rise of a swing to `height`: timing.rise, or longer so that it stays under the gait's
// max_swing_speed.
double rise_duration(const robot::Robot& robot, const ExecutionTiming& timing, double height) {
  return std::max(timing.rise, kPeakSpeed * height / robot.gait.max_swing_speed);
}

// A swing lasts at least `least` s, and long enough for its sole's centre to stay under the
// gait's max_swing_speed horizontally: a horizontal span of (9/4) d / v_max for the distance d,
// plus the time to rise to h_clear at a lift-off and to come down from it at a landing
// (execution.cpp's horizontal_span).
double swing_duration(const robot::Robot& robot, double least, const Phase& p, int ends_on_floor) {
  const double clear = p.swing_rise * wpg::inverse_smooth_profile(std::min(1.0, robot.gait.h_clear / p.swing_height));
  const double distance = std::hypot(p.swing_to.x - p.swing_from.x, p.swing_to.y - p.swing_from.y);
  return std::max(least, kPeakSpeed * distance / robot.gait.max_swing_speed + ends_on_floor * clear);
}
}  // namespace

Timeline execution_timeline(const robot::Robot& robot, const wpg::StepsFile& steps, const ExecutionTiming& timing,
                            const std::vector<double>& extra) {
  ensure(!steps.steps.empty(), "execution_timeline: no steps");
  ensure(timing.single_support > 0 && timing.double_support > 0 && timing.first_descent > 0 && timing.final_rise > 0 &&
             timing.settle >= 0 && timing.rise > 0,
         "execution_timeline: durations must be positive");
  ensure(2 * timing.rise <= timing.single_support && timing.rise <= timing.first_descent && timing.rise <= timing.final_rise,
         "execution_timeline: the rise and the descent must fit in a swing");
  for (std::size_t k = 0; k <= steps.steps.size(); ++k)
    ensure(2 * rise_duration(robot, timing, swing_height(robot, steps, k)) <= timing.single_support,
           "execution_timeline: a swing height whose rise and descent do not fit in a swing");
  const std::size_t n = steps.steps.size();
  Timeline tl;
  double t = 0;
  auto add = [&](double duration, Phase p) {
    const std::size_t i = tl.phases.size();
    if (i < extra.size()) duration += extra[i];
    p.begin = t, p.end = t + duration;
    t = p.end;
    if (duration > 0) tl.phases.push_back(p);
  };
  Side support = steps.first_support;
  Placement stance{0, 0, 0}, swing = via_point(robot, support, stance);
  double swing_z = swing_height(robot, steps, 0);  // the first swing starts in the air
  for (std::size_t k = 0; k < n; ++k) {
    const Placement landing = wpg::compose(stance, steps.steps[k]);
    Phase ss;
    ss.single_support = true;
    ss.support = support, ss.support_pose = stance, ss.swing_from = swing, ss.swing_to = landing;
    ss.swing_height = swing_height(robot, steps, k), ss.swing_from_z = swing_z, ss.swing_to_z = 0;
    ss.swing_rise = rise_duration(robot, timing, ss.swing_height);
    ss.zmp_from = ss.zmp_to = centre(stance);
    add(k == 0 ? swing_duration(robot, timing.first_descent, ss, 1) : swing_duration(robot, timing.single_support, ss, 2), ss);
    Phase ds;
    ds.support = support, ds.support_pose = stance, ds.swing_from = ds.swing_to = landing;
    ds.zmp_from = centre(stance), ds.zmp_to = centre(landing);
    add(timing.double_support, ds);
    // The landed foot becomes the support; the other lifts off from where it stands.
    swing = stance, stance = landing, swing_z = 0;
    support = robot::other(support);
  }
  Phase rise;
  rise.single_support = true;
  rise.support = support, rise.support_pose = stance, rise.swing_from = swing, rise.swing_to = via_point(robot, support, stance);
  rise.swing_height = rise.swing_to_z = swing_height(robot, steps, n), rise.swing_from_z = 0;
  rise.swing_rise = rise_duration(robot, timing, rise.swing_height);
  rise.zmp_from = rise.zmp_to = centre(stance);
  add(swing_duration(robot, timing.final_rise, rise, 1), rise);
  Phase settle = rise;
  settle.swing_from = settle.swing_to;
  settle.swing_from_z = settle.swing_to_z;
  add(timing.settle, settle);
  return tl;
}

std::size_t step_at(const Timeline& timeline, double t) {
  std::size_t shifts = 0;
  for (const Phase& p : timeline.phases)
    if (!p.single_support && p.end <= t) ++shifts;
  return shifts;
}

}  // namespace footlab::planners::preview
