#include "planners/wpg/smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/sampling.hpp"
#include "planners/wpg/support_polygon.hpp"

namespace footlab::planners::wpg {

OverlapSearch largest_acceptable_overlap(double delta_max, const std::function<bool(double)>& acceptable,
                                         int max_evaluations, const std::function<bool()>& stop) {
  OverlapSearch r;
  r.delta_max = delta_max;
  if (delta_max <= 0) return r;
  auto stopped = [&] {
    if (r.evaluations >= max_evaluations || (stop && stop())) return r.interrupted = true;
    return false;
  };
  if (stopped()) return r;
  ++r.evaluations;
  if (acceptable(delta_max)) {
    r.delta = delta_max;
    return r;
  }
  double lo = 0, hi = delta_max;
  while (!stopped()) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    ++r.evaluations;
    (acceptable(mid) ? lo : hi) = mid;
  }
  // Running out of budget is the normal end of a dichotomy; only an external stop interrupts.
  r.interrupted = stop && stop();
  r.delta = lo;
  return r;
}

bool swing_foot_acceptable(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end) {
  return swing_foot_acceptable(robot, seq, t_begin, t_end, robot.gait.max_swing_speed);
}

double max_swing_speed(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end) {
  double v = 0;
  for (double t = t_begin; t <= t_end + 1e-12; t += robot.gait.sample_dt) {
    const State s = seq.at(t);
    for (int f = 0; f < 2; ++f) v = std::max(v, s.foot_velocity[f].head<3>().norm());
  }
  return v;
}

namespace {
constexpr double kSpeedMargin = 1e-3;  // relative: see swing_foot_acceptable
}  // namespace

bool swing_foot_acceptable(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end,
                           double max_speed) {
  const double dt = robot.gait.sample_dt;
  // The speed is tested at the output's sample times and halfway between them, against the
  // bound less kSpeedMargin: the output is sampled at other phases of a half-step than the ones
  // tested here (an overlap shifts every later half-step in time), and the motion's check
  // measures the speed between two samples (motion_report.cpp), which a peak between the tested
  // times raises by at most |v''| (dt/4)^2 / 2: within the margin for |v''| up to 2,500 m/s^3
  // (the swings' is of the order of 200 m/s^3).
  const double vmax2 = std::pow(max_speed * (1 - kSpeedMargin), 2);
  // A foot moves horizontally (or turns) at t when the horizontal ramp of a half-step that
  // swings it is running: exact, from the ramps' times, so that a ramp starting between two
  // samples is seen too (the times just after each ramp starts and before it ends are checked).
  auto moving = [&](int foot, double t) {
    for (std::size_t j = 0; j < seq.size(); ++j) {
      const HalfStep& h = seq.half_step(j);
      if (static_cast<int>(robot::other(h.support())) != foot) continue;
      if (seq.start(j) + h.horizontal_begin() < t && t < seq.start(j) + h.horizontal_end()) return true;
    }
    return false;
  };
  auto acceptable_at = [&](double t) {
    const State s = seq.at(t);
    for (int f = 0; f < 2; ++f) {
      if (s.foot[f][2] < -1e-12) return false;
      if (s.foot_velocity[f].head<3>().squaredNorm() > vmax2) return false;
      if (s.foot[f][2] < robot.gait.h_clear - 1e-12 && moving(f, t)) return false;
    }
    return true;
  };
  for (double i = std::ceil(t_begin / dt - 1e-9); i * dt <= t_end + 1e-12; ++i) {
    if (!acceptable_at(i * dt)) return false;
    const double half = (i + 0.5) * dt;
    if (half <= t_end && !acceptable_at(half)) return false;
  }
  for (std::size_t j = 0; j < seq.size(); ++j) {
    const HalfStep& h = seq.half_step(j);
    for (double t : {seq.start(j) + h.horizontal_begin() + 1e-9, seq.start(j) + h.horizontal_end() - 1e-9})
      if (t >= t_begin && t <= t_end && !acceptable_at(t)) return false;
  }
  return true;
}

bool ground_contact_acceptable(const robot::Robot&, const Sequence& seq) {
  // The only flight risk is a downward half-step followed by an upward one: the landing foot
  // touches down at s_k + (end of its swing), the other lifts off at s_{k+1} + (start of its).
  for (std::size_t k = 0; k + 1 < seq.size(); ++k)
    if (seq.half_step(k).kind() == HalfStepKind::downward &&
        seq.start(k + 1) + seq.half_step(k + 1).swing_begin() < seq.start(k) + seq.half_step(k).swing_end() - 1e-12)
      return false;
  return true;
}

bool zmp_support_acceptable(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end) {
  return min_zmp_support_margin(robot, seq, t_begin, t_end).min_margin >= robot.gait.zmp_margin;
}

TrajectoryCheck kinematic_check(const robot::Robot& robot, const robot::SelfCollision& collision) {
  return [&robot, &collision](const Sequence& seq, double t_begin, double t_end) {
    // On the global grid of multiples of dt: the samples of the final output are the ones checked.
    const double dt = robot.gait.sample_dt;
    const std::vector<Sample> s = sample(robot, seq, dt, std::ceil(t_begin / dt - 1e-9) * dt, t_end);
    return kinematic_summary(robot, collision, s, true).feasible();
  };
}

namespace {
// The part of the trajectory that Delta_k changes (later half-steps only shift in time).
std::pair<double, double> window(const Sequence& seq, std::size_t k) {
  return {seq.start(k), seq.start(k + 1) + seq.half_step(k + 1).duration()};
}

bool same_support(const Sequence& seq, std::size_t k) {
  return seq.half_step(k).kind() == HalfStepKind::upward && seq.half_step(k + 1).kind() == HalfStepKind::downward;
}
}  // namespace

double overlap_bound(const robot::Robot& robot, const Sequence& seq, std::size_t k, int max_evaluations) {
  const double T = seq.half_step(k).duration();
  if (!same_support(seq, k)) return T;
  // The upward shift ends at s_k + t2, the downward one starts at s_k + T - Delta + t1.
  const double gap_bound = T - (robot.gait.t2() - robot.gait.t1) - robot.gait.min_shift_gap;
  Sequence trial = seq;
  trial.set_overlap(k, 0);
  const auto [a0, b0] = window(trial, k);
  const double speed = std::max(robot.gait.max_swing_speed, max_swing_speed(robot, trial, a0, b0) * (1 + 1e-12));
  const OverlapSearch s = largest_acceptable_overlap(
      std::clamp(gap_bound, 0.0, T),
      [&](double d) {
        trial.set_overlap(k, d);
        const auto [a, b] = window(trial, k);
        return swing_foot_acceptable(robot, trial, a, b, speed);
      },
      max_evaluations);
  return s.delta;
}

OverlapSearch smooth_overlap(const robot::Robot& robot, Sequence& seq, std::size_t k, const TrajectoryCheck& check,
                             const SmoothingOptions& options, double max_delta) {
  if (!(max_delta > 0)) {  // the junction is too close to change
    seq.set_overlap(k, 0);
    return {};
  }
  const double bound = std::min(overlap_bound(robot, seq, k), max_delta);
  Sequence trial = seq;
  const OverlapSearch s = largest_acceptable_overlap(
      bound,
      [&](double d) {
        trial.set_overlap(k, d);
        const auto [a, b] = window(trial, k);
        if (options.require_ground_contact && !ground_contact_acceptable(robot, trial)) return false;
        if (options.require_zmp_support && !zmp_support_acceptable(robot, trial, a, b)) return false;
        return !check || check(trial, a, b);
      },
      options.max_evaluations, options.stop);
  seq.set_overlap(k, s.delta);
  return s;
}

SmoothingResult smooth(const robot::Robot& robot, Sequence& seq, const TrajectoryCheck& check,
                       const SmoothingOptions& options) {
  SmoothingResult result;
  result.raw_duration = seq.duration();
  for (std::size_t k = 0; k + 1 < seq.size(); ++k) {
    if (options.stop && options.stop()) break;
    result.searches.push_back(smooth_overlap(robot, seq, k, check, options));
  }
  result.smoothed_duration = seq.duration();
  return result;
}

}  // namespace footlab::planners::wpg
