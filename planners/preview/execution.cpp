#include "planners/preview/execution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <tuple>
#include <utility>

#include <Eigen/LU>

#include "planners/wpg/profile.hpp"
#include "planners/wpg/support_polygon.hpp"
#include "planners/wpg/waist_drop.hpp"
#include "support/error.hpp"

namespace footlab::planners::preview {

ExecutionGenerator::ExecutionGenerator(const robot::Robot& robot, ExecutionParameters parameters)
    : robot_(robot), parameters_(parameters) {
  ensure(parameters.dt > 0 && parameters.soft_start >= 0 && parameters.timing.settle >= 2 * parameters.dt,
         "ExecutionGenerator: dt and the settle must be positive, the soft start not negative");
}

namespace {

// When the swing foot of a single-support phase moves horizontally: from the floor it first
// rises to h_clear (over its rise of p.swing_rise s to its height), in the air (a via-point
// posture) it moves from the phase's start; to the floor it ends at h_clear on its way down.
std::pair<double, double> horizontal_span(const robot::Robot& robot, const Phase& p) {
  const double clear = p.swing_rise * wpg::inverse_smooth_profile(std::min(1.0, robot.gait.h_clear / p.swing_height));
  return {p.swing_from_z == 0 ? p.begin + clear : p.begin, p.swing_to_z == 0 ? p.end - clear : p.end};
}

// The swing's horizontal path. A swing from the floor to the floor passes the via point as the
// half-steps do ((4.24)-(4.26): (0, +-via_y) in the support foot's frame, with its orientation),
// at the middle of its horizontal span, so that it stays beside the support foot instead of
// cutting across what the planner's transitions step over: x, y and yaw follow the parabola
// through lift-off, via point and landing at the progress 0, 1/2 and 1, the progress rising by F
// over the span (so the foot is not at rest at the via point: a rest there would double its
// speed). A swing that starts or ends in the air (the walk's first and last swings, in the
// via-point posture) goes straight.
struct SwingPath {
  double begin = 0, end = 0;  // the horizontal span
  std::optional<wpg::Placement> via;
};
SwingPath swing_path(const robot::Robot& robot, const Phase& p) {
  SwingPath s;
  std::tie(s.begin, s.end) = horizontal_span(robot, p);
  if (p.swing_from_z == 0 && p.swing_to_z == 0)
    s.via = via_point(robot, p.support, p.support_pose);
  return s;
}

// The swing foot's x, y, yaw (f[0], f[1], f[3]) and their rates along the path at t.
void swing_horizontal(const Phase& p, const SwingPath& path, double t, Eigen::Vector4d& f, Eigen::Vector4d& v) {
  const wpg::Jet u = wpg::SmoothRamp(0, 1, path.begin, path.end).at(t);
  const Eigen::Vector3d a{p.swing_from.x, p.swing_from.y, p.swing_from.yaw}, b{p.swing_to.x, p.swing_to.y, p.swing_to.yaw};
  Eigen::Vector3d x = a + u.v * (b - a), dx = u.d * (b - a);
  if (path.via) {
    // Lagrange's quadratic through a, m, b at 0, 1/2, 1: the straight line plus 4 u (1 - u) times
    // the via point's offset from the line's middle.
    const Eigen::Vector3d m{path.via->x, path.via->y, path.via->yaw};
    const Eigen::Vector3d bulge = m - (a + b) / 2;
    x += 4 * u.v * (1 - u.v) * bulge;
    dx += 4 * (1 - 2 * u.v) * u.d * bulge;
  }
  f[0] = x[0], f[1] = x[1], f[3] = x[2];
  v[0] = dx[0], v[1] = dx[1], v[3] = dx[2];
}

// The swing foot of a single-support phase (§4.2.1's rule, as in wpg::HalfStep): z by F up
// over the first p.swing_rise s and down over the last, x, y and yaw by F along swing_path.
void swing_foot(const robot::Robot& robot, const Phase& p, double t, Eigen::Vector4d& f, Eigen::Vector4d& v) {
  const double h = p.swing_height, rise = p.swing_rise;
  wpg::Jet z{h, 0, 0};
  if (p.swing_from_z == 0 && t < p.begin + rise) z = wpg::SmoothRamp(0, h, p.begin, p.begin + rise).at(t);
  if (p.swing_to_z == 0 && t > p.end - rise) z = wpg::SmoothRamp(h, 0, p.end - rise, p.end).at(t);
  swing_horizontal(p, swing_path(robot, p), t, f, v);
  f[2] = z.v, v[2] = z.d;
}

// The ZMP reference: constant in single support, F from sole centre to sole centre in double
// support (C^2, so the controller's jerk has no jump for the check's central difference to see).
Eigen::Vector2d zmp_reference(const Phase& p, double t) {
  const double x = wpg::SmoothRamp(p.zmp_from.x(), p.zmp_to.x(), p.begin, p.end).at(t).v;
  const double y = wpg::SmoothRamp(p.zmp_from.y(), p.zmp_to.y(), p.begin, p.end).at(t).v;
  return {x, y};
}

// The feet and waist yaw of the timeline at t, the CoM left out.
void set_feet(const robot::Robot& robot, const Timeline& tl, double t, wpg::State& st) {
  const Phase& p = tl.at(t);
  const int su = static_cast<int>(p.support), sw = static_cast<int>(robot::other(p.support));
  st.foot[su] << p.support_pose.x, p.support_pose.y, 0, p.support_pose.yaw;
  st.foot_velocity[su].setZero();
  if (p.single_support) {
    swing_foot(robot, p, t, st.foot[sw], st.foot_velocity[sw]);
  } else {
    st.foot[sw] << p.swing_from.x, p.swing_from.y, 0, p.swing_from.yaw;
    st.foot_velocity[sw].setZero();
  }
  // The waist's yaw is the mean of the feet's (§4.3.1, the half-steps' convention): it turns
  // with the swing foot by half its turn, and each hip's yaw moves between its values at
  // lift-off and at landing, which the transition model checked, and the via point's.
  st.waist_yaw = (st.foot[su][3] + st.foot[sw][3]) / 2;
}

// The highest waist at which every leg keeps its knee bent by knee_min_deg along the samples
// (the waist at the CoM horizontally, with its yaw; each foot flat at its height).
double highest_waist_along(const robot::Robot& robot, const std::vector<wpg::Sample>& samples) {
  double highest = std::numeric_limits<double>::infinity();
  for (const wpg::Sample& s : samples) {
    const double c = std::cos(s.state.waist_yaw), n = std::sin(s.state.waist_yaw);
    for (Side side : {Side::left, Side::right}) {
      const double hy = robot::lateral_sign(side) * robot.legs.hip_offset_y;
      const Eigen::Vector4d& f = s.state.foot[static_cast<int>(side)];
      highest = std::min(highest, f[2] + wpg::highest_waist(robot, s.state.com.x() - n * hy, s.state.com.y() + c * hy,
                                                             f[0], f[1]));
    }
  }
  return highest;
}

// The controller's trajectory of one axis, then from tick `brake` on the degree-7 polynomial
// from the cart's state there (its jerk over the tick before) to rest at the last reference at
// the last tick: c(s) = sum_i a_i s^i, a_0..a_3 from the start, a_4..a_7 from c(tau) = r and
// c', c'', c''' = 0 at tau.
AxisTrajectory track_then_stop(const PreviewController& controller, const std::vector<double>& reference, int soft_start,
                               std::size_t brake) {
  std::vector<double> jerk;
  AxisTrajectory a = controller.track(reference, soft_start, &jerk);
  const std::size_t n = reference.size();
  if (brake == 0 || brake + 1 >= n) return a;
  const double dt = controller.model().dt, tau = static_cast<double>(n - 1 - brake) * dt;
  const double z_over_g = controller.model().z_c / controller.model().g;
  Eigen::Matrix<double, 8, 1> c = Eigen::Matrix<double, 8, 1>::Zero();
  c[0] = a.c[brake], c[1] = a.cd[brake], c[2] = a.cdd[brake] / 2, c[3] = jerk[brake - 1] / 6;
  // Row r: the r-th derivative at tau; column i: of s^i.
  auto derivative = [&](int r, int i) {
    double f = 1;
    for (int j = 0; j < r; ++j) f *= i - j;
    return i < r ? 0.0 : f * std::pow(tau, i - r);
  };
  Eigen::Matrix4d M;
  Eigen::Vector4d rhs(reference.back(), 0, 0, 0);
  for (int r = 0; r < 4; ++r) {
    for (int i = 0; i < 4; ++i) rhs[r] -= derivative(r, i) * c[i];
    for (int i = 4; i < 8; ++i) M(r, i - 4) = derivative(r, i);
  }
  c.tail<4>() = M.fullPivLu().solve(rhs);
  for (std::size_t k = brake + 1; k < n; ++k) {
    const double s = static_cast<double>(k - brake) * dt;
    double v = 0, d = 0, dd = 0;
    for (int i = 7; i >= 0; --i) {  // Horner for the value and both derivatives
      dd = dd * s + 2 * d;
      d = d * s + v;
      v = v * s + c[i];
    }
    a.c[k] = v, a.cd[k] = d, a.cdd[k] = dd, a.p[k] = v - z_over_g * dd;
  }
  return a;
}

}  // namespace

// The CoM of a timeline (no IK yet): the ZMP reference, the feet, the controller on both axes
// with its soft start and exact stop, and the waist drop.
Execution ExecutionGenerator::pendulum(const Timeline& timeline) const {
  const robot::GaitParameters& G = robot_.gait;
  const ExecutionParameters& P = parameters_;
  Execution w;
  w.timeline = timeline;
  const double dt = P.dt, end = w.timeline.duration();
  const double settle = w.timeline.phases.back().end - w.timeline.phases.back().begin;
  const std::size_t n = static_cast<std::size_t>(std::floor(end / dt + 1e-9)) + 1;
  const std::size_t brake = static_cast<std::size_t>(std::lround((end - settle) / dt));
  const int soft_start = static_cast<int>(std::lround(P.soft_start / dt));
  std::vector<double> rx(n), ry(n);
  w.zmp_reference.resize(n);
  w.samples.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    w.zmp_reference[k] = zmp_reference(w.timeline.at(t), t);
    rx[k] = w.zmp_reference[k].x(), ry[k] = w.zmp_reference[k].y();
    w.samples[k].t = t;
    set_feet(robot_, w.timeline, t, w.samples[k].state);
  }
  // The waist drop: the CoM depends on the pendulum's height, which depends on the drop; a few
  // rounds from no drop, each lowering the waist to what the last CoM needs (plus 1 mm) until the
  // CoM at that height needs no more.
  double drop = 0;
  AxisTrajectory cx, cy;
  for (int round = 0;; ++round) {
    const PreviewController controller({G.z_c - drop, G.g, dt}, P.weights);
    cx = track_then_stop(controller, rx, soft_start, brake), cy = track_then_stop(controller, ry, soft_start, brake);
    for (std::size_t k = 0; k < n; ++k) w.samples[k].state.com = {cx.c[k], cy.c[k]};
    const double needed = std::clamp(G.waist_height - highest_waist_along(robot_, w.samples), 0.0, G.max_waist_drop);
    if (needed <= drop || round == 5 || drop >= G.max_waist_drop) break;
    drop = std::min(G.max_waist_drop, needed + 1e-3);
  }
  w.waist_drop = drop, w.waist_z = G.waist_height - drop, w.cart_height = G.z_c - drop;
  for (std::size_t k = 0; k < n; ++k) {
    wpg::State& st = w.samples[k].state;
    st.com_velocity = {cx.cd[k], cy.cd[k]};
    st.com_acceleration = {cx.cdd[k], cy.cdd[k]};
    st.zmp = {cx.p[k], cy.p[k]};
    st.waist_z = w.waist_z;
  }
  w.duration = w.samples.back().t;
  return w;
}

namespace {

// The swing phases whose foot moves faster than the gait's max_swing_speed (sampled every dt),
// by index.
std::vector<std::size_t> fast_swings(const robot::Robot& robot, const Timeline& timeline, double dt) {
  std::vector<std::size_t> fast;
  const double bound = robot.gait.max_swing_speed;
  if (!(bound > 0)) return fast;
  for (std::size_t i = 0; i < timeline.phases.size(); ++i) {
    const Phase& p = timeline.phases[i];
    if (!p.single_support) continue;
    Eigen::Vector4d f, v;
    for (double t = p.begin; t <= p.end; t += dt) {
      swing_foot(robot, p, t, f, v);
      if (v.head<3>().norm() > bound) {
        fast.push_back(i);
        break;
      }
    }
  }
  return fast;
}

}  // namespace

Execution ExecutionGenerator::generate(const wpg::StepsFile& steps) const {
  const ExecutionParameters& P = parameters_;
  std::vector<double> extra(2 * steps.steps.size() + 2, 0.0);
  // First the swings too fast for max_swing_speed (the via point's path is longer than the
  // straight line): each is lengthened until it is not (the feet do not depend on the CoM).
  for (int round = 0; round < P.max_lengthenings; ++round) {
    const std::vector<std::size_t> fast = fast_swings(robot_, execution_timeline(robot_, steps, P.timing, extra), P.dt);
    if (fast.empty()) break;
    for (std::size_t i : fast) extra[std::min(i, extra.size() - 1)] += P.lengthening;
  }
  Execution w = pendulum(execution_timeline(robot_, steps, P.timing, extra));
  for (int round = 0; round < P.max_lengthenings; ++round) {
    // The first sample where the ZMP is less than zmp_margin inside the support polygon.
    const auto low = std::find_if(w.samples.begin(), w.samples.end(), [&](const wpg::Sample& s) {
      return wpg::zmp_support_margin(robot_, s.state) < robot_.gait.zmp_margin;
    });
    if (low == w.samples.end()) break;
    const auto phase = std::find_if(w.timeline.phases.begin(), w.timeline.phases.end(),
                                    [&](const Phase& p) { return low->t <= p.end; });
    extra[static_cast<std::size_t>(std::min<std::ptrdiff_t>(phase - w.timeline.phases.begin(),
                                                             static_cast<std::ptrdiff_t>(extra.size()) - 1))] += P.lengthening;
    w = pendulum(execution_timeline(robot_, steps, P.timing, extra));
  }
  w.lengthened = std::accumulate(extra.begin(), extra.end(), 0.0);
  wpg::solve_ik(robot_, w.samples);
  for (const wpg::Sample& s : w.samples) w.all_reachable = w.all_reachable && s.reachable;
  return w;
}

}  // namespace footlab::planners::preview
