// Verbatim copies of the functions of commit 068dd43 (wpg_baseline.hpp); only the namespace
// differs, and two calls name it (argument-dependent lookup would also find wpg's).
#include "bench/planners/wpg/baseline/wpg_baseline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/error.hpp"

namespace footlab::planners::wpg::baseline {

Jet SmoothRamp::inside(double t) const {
  const Jet s = smooth_profile((t - t_begin) * inv_span);
  const double h = b - a;
  return {a + h * s.v, h * s.d * inv_span, h * s.dd * (inv_span * inv_span)};
}

namespace {
// Particular solution r = p + p''/w^2 of the phase containing t (p'''' = 0 for a cubic), with
// r' = p' + p'''/w^2 and r'' = p''.
Jet particular(const CubicShift& p, double t, double inv_w2, int phase) {
  if (phase == 0) return {p.a, 0, 0};
  if (phase == 2) return {p.b, 0, 0};
  const Jet j = p.polynomial(t);
  return {j.v + j.dd * inv_w2, j.d + p.third_derivative() * inv_w2, j.dd};
}
}  // namespace

ComAxis::ComAxis(Pendulum pendulum, CubicShift zmp, double T, double v0)
    : pendulum_(pendulum), zmp_(zmp), T_(T), v0_(v0), omega_(pendulum.omega()), inv_w2_(1 / (omega_ * omega_)) {
  ensure(0 < zmp.t1 && zmp.t1 < zmp.t2 && zmp.t2 < T, "ComAxis: phases must satisfy 0 < t1 < t2 < T");
  const double w = omega_;
  phase_start_ = {0, zmp.t1, zmp.t2};
  h_[0] = 0;
  hd_[0] = v0 / w;
  for (int i = 1; i < 3; ++i) {
    const double s = phase_start_[i] - phase_start_[i - 1];
    const double c = std::cosh(w * s), sh = std::sinh(w * s);
    const double h = h_[i - 1] * c + hd_[i - 1] * sh;
    const double hd = h_[i - 1] * sh + hd_[i - 1] * c;
    // x and x' are continuous: the homogeneous part absorbs the jumps of r and r'.
    const double t = phase_start_[i];
    const Jet before = particular(zmp, t, inv_w2_, i - 1), after = particular(zmp, t, inv_w2_, i);
    h_[i] = h - (after.v - before.v);
    hd_[i] = hd - (after.d - before.d) / w;
  }
}

ComAxis::Hyperbolic ComAxis::hyperbolic(double t) const {
  const int phase = t < zmp_.t1 ? 0 : (t < zmp_.t2 ? 1 : 2);
  if (at_rest_) return {phase, 1, 0};  // no exponential in the at-rest form
  const double e = std::exp(omega_ * (t - phase_start_[phase])), ei = 1 / e;
  return {phase, 0.5 * (e + ei), 0.5 * (e - ei)};
}

Jet ComAxis::com(double t) const { return com(t, hyperbolic(t)); }

Jet ComAxis::com(double t, const Hyperbolic& hy) const {
  if (at_rest_) return rest_com(t);
  const int phase = hy.phase;
  const double w = omega_, c = hy.cosh, sh = hy.sinh;
  const double h = h_[phase] * c + hd_[phase] * sh;
  const double hd = w * (h_[phase] * sh + hd_[phase] * c);
  const Jet r = particular(zmp_, t, inv_w2_, phase);
  return {r.v + h, r.d + hd, r.dd + w * w * h};
}

ComAxis ComAxis::closed_form(Pendulum pendulum, CubicShift zmp, double T) {
  const ComAxis free(pendulum, zmp, T, 0.0);
  const double w = pendulum.omega();
  const double miss = free.com(T).v - zmp.b;
  return ComAxis(pendulum, zmp, T, -miss * w / std::sinh(w * T));
}

ComAxis ComAxis::dichotomy(Pendulum pendulum, CubicShift zmp, double T, int* iterations) {
  auto end_error = [&](double v0) { return ComAxis(pendulum, zmp, T, v0).com(T).v - zmp.b; };
  double lo = -1, hi = 1;
  int n = 0;
  while (end_error(lo) > 0) lo *= 2, ++n;
  while (end_error(hi) < 0) hi *= 2, ++n;
  for (; n < 400; ++n) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (end_error(mid) < 0 ? lo : hi) = mid;
  }
  if (iterations) *iterations = n;
  const double v = std::abs(end_error(lo)) <= std::abs(end_error(hi)) ? lo : hi;
  return ComAxis(pendulum, zmp, T, v);
}

namespace {
// S(u) = 35u^4 - 84u^5 + 70u^6 - 20u^7 and its derivatives S' .. S'''' (Horner).
struct Septic {
  double s, d1, d2, d3, d4;
};
Septic septic(double u) {
  return {u * u * u * u * (35 + u * (-84 + u * (70 - 20 * u))),
          u * u * u * (140 + u * (-420 + u * (420 - 140 * u))),
          u * u * (420 + u * (-1680 + u * (2100 - 840 * u))),
          u * (840 + u * (-5040 + u * (8400 - 4200 * u))),
          840 + u * (-10080 + u * (25200 - 16800 * u))};
}
}  // namespace

ComAxis ComAxis::at_rest(Pendulum pendulum, CubicShift zmp, double T) {
  ensure(0 < zmp.t1 && zmp.t1 < zmp.t2 && zmp.t2 < T, "ComAxis: phases must satisfy 0 < t1 < t2 < T");
  ComAxis c;
  c.pendulum_ = pendulum;
  c.zmp_ = zmp;
  c.T_ = T;
  c.omega_ = pendulum.omega();
  c.inv_w2_ = 1 / (c.omega_ * c.omega_);
  c.phase_start_ = {0, zmp.t1, zmp.t2};
  c.at_rest_ = true;
  c.inv_tau_ = 1 / (zmp.t2 - zmp.t1);
  return c;
}

Jet ComAxis::rest_com(double t) const {
  if (t <= zmp_.t1) return {zmp_.a, 0, 0};
  if (t >= zmp_.t2) return {zmp_.b, 0, 0};
  const Septic s = septic((t - zmp_.t1) * inv_tau_);
  const double h = zmp_.b - zmp_.a, k = inv_tau_;
  return {zmp_.a + h * s.s, h * s.d1 * k, h * s.d2 * (k * k)};
}

Jet ComAxis::rest_zmp(double t) const {
  if (t <= zmp_.t1) return {zmp_.a, 0, 0};
  if (t >= zmp_.t2) return {zmp_.b, 0, 0};
  // p = x - x''/w^2 (4.1), and its derivatives from those of x.
  const Septic s = septic((t - zmp_.t1) * inv_tau_);
  const double h = zmp_.b - zmp_.a, k = inv_tau_, k2 = k * k, c = inv_w2_ * k2;
  return {zmp_.a + h * (s.s - c * s.d2), h * k * (s.d1 - c * s.d3), h * k2 * (s.d2 - c * s.d4)};
}

namespace {

ComAxis solve_axis(const Pendulum& p, const CubicShift& z, double T, BoundarySolve solve) {
  switch (solve) {
    case BoundarySolve::closed_form: return ComAxis::closed_form(p, z, T);
    case BoundarySolve::dichotomy: return ComAxis::dichotomy(p, z, T);
    case BoundarySolve::at_rest: break;
  }
  return ComAxis::at_rest(p, z, T);
}

// ZMP and CoM go from the midpoint of the feet to the support foot's centre (upward, eqs.
// 4.11-4.14) or back (downward).
CubicShift zmp_shift(HalfStepKind kind, double mid, const robot::GaitParameters& G) {
  return kind == HalfStepKind::upward ? CubicShift{mid, 0, G.t1, G.t2()}
                                      : CubicShift{0, mid, G.t1, G.t2()};
}

}  // namespace

HalfStep::HalfStep(const robot::Robot& robot, HalfStepKind kind, Side support, Placement support_pose,
                   Placement ground, BoundarySolve solve)
    : kind_(kind),
      support_(support),
      support_pose_(support_pose),
      ground_(ground),
      T_(robot.gait.T),
      com_x_(solve_axis({robot.gait.z_c, robot.gait.g}, zmp_shift(kind, ground.x / 2, robot.gait), T_, solve)),
      com_y_(solve_axis({robot.gait.z_c, robot.gait.g}, zmp_shift(kind, ground.y / 2, robot.gait), T_, solve)) {
  const robot::GaitParameters& G = robot.gait;
  cos_yaw_ = std::cos(support_pose.yaw);
  sin_yaw_ = std::sin(support_pose.yaw);
  const double via_y = robot::lateral_sign(robot::other(support)) * G.via_y;
  // The swing foot moves only while the other foot is the only support, after the ZMP shift
  // of an upward half-step ([t2, T]) and before that of a downward one ([0, t1]): the ZMP is
  // then at the support foot's centre. It rises to via_z over the first share rise_fraction of
  // the swing (upward; downward it comes down over the last share). It leaves and lands
  // vertically (§4.2.1): its horizontal motion and turn wait until it is h_clear high (and at
  // least a share lift_fraction of the swing), and end when it comes back down to h_clear (F's
  // symmetry B(u) + B(1 - u) = 1).
  const double swing = kind == HalfStepKind::upward ? T_ - G.t2() : G.t1, rise = G.rise_fraction * swing;
  const double lift = std::max(swing * G.lift_fraction, rise * inverse_smooth_profile(G.h_clear / G.via_z));
  if (kind == HalfStepKind::upward) {
    swing_z_ = {0, G.via_z, G.t2(), G.t2() + rise};
    swing_x_ = {ground.x, 0, G.t2() + lift, T_};  // (4.24)
    swing_y_ = {ground.y, via_y, G.t2() + lift, T_};  // (4.25)
    swing_yaw_ = {ground.yaw, 0, G.t2() + lift, T_};  // (4.26)
    // The waist's yaw is the mean of the feet's (§4.3.1), as in today's code (the frozen code had
    // (4.15)'s support orientation; changed so that both sample the same motion).
    waist_yaw_ = {ground.yaw / 2, 0, G.t2() + lift, T_};
  } else {
    swing_z_ = {G.via_z, 0, G.t1 - rise, G.t1};
    swing_x_ = {0, ground.x, 0, G.t1 - lift};
    swing_y_ = {via_y, ground.y, 0, G.t1 - lift};
    swing_yaw_ = {0, ground.yaw, 0, G.t1 - lift};
    waist_yaw_ = {0, ground.yaw / 2, 0, G.t1 - lift};  // the mean of the feet's (§4.3.1)
  }
}

State HalfStep::at(double t) const {
  const double c = cos_yaw_, s = sin_yaw_;
  auto rotate = [&](double x, double y) { return Eigen::Vector2d(c * x - s * y, s * x + c * y); };
  const Eigen::Vector2d origin(support_pose_.x, support_pose_.y);
  State st;
  // Both axes share w and the phase times (§4.2.1): one exp for the two (4.4).
  const ComAxis::Hyperbolic hy = com_x_.hyperbolic(t);
  const Jet cx = com_x_.com(t, hy), cy = com_y_.same_phases(com_x_) ? com_y_.com(t, hy) : com_y_.com(t), px = com_x_.zmp(t), py = com_y_.zmp(t);
  st.com = origin + rotate(cx.v, cy.v);
  st.com_velocity = rotate(cx.d, cy.d);
  st.com_acceleration = rotate(cx.dd, cy.dd);
  st.zmp = origin + rotate(px.v, py.v);
  st.waist_yaw = support_pose_.yaw + waist_yaw_.at(t).v;
  const Jet fx = swing_x_.at(t), fy = swing_y_.at(t), fz = swing_z_.at(t), fyaw = swing_yaw_.at(t);
  const int sw = static_cast<int>(robot::other(support_)), su = static_cast<int>(support_);
  const Eigen::Vector2d p = origin + rotate(fx.v, fy.v), v = rotate(fx.d, fy.d);
  st.foot[sw] << p.x(), p.y(), fz.v, support_pose_.yaw + fyaw.v;
  st.foot_velocity[sw] << v.x(), v.y(), fz.d, fyaw.d;
  st.foot[su] << support_pose_.x, support_pose_.y, 0, support_pose_.yaw;
  return st;
}



Sequence::Sequence(std::vector<HalfStep> half_steps) : steps_(std::move(half_steps)) {
  ensure(!steps_.empty(), "Sequence: no half-steps");
  overlaps_.assign(steps_.size() - 1, 0.0);
  initial_.reserve(steps_.size());
  for (const HalfStep& h : steps_) initial_.push_back(h.at(0).values_only());
  update();
}

void Sequence::set_overlap(std::size_t k, double delta) {
  ensure(k < overlaps_.size(), "Sequence::set_overlap: no such pair");
  ensure(delta >= 0 && delta <= steps_[k].duration(), "Sequence::set_overlap: overlap outside [0, T]");
  overlaps_[k] = delta;
  update();
}

void Sequence::update() {
  starts_.assign(steps_.size(), 0.0);
  base_.assign(steps_.size(), initial_[0]);
  for (std::size_t k = 1; k < steps_.size(); ++k) {
    starts_[k] = starts_[k - 1] + steps_[k - 1].duration() - overlaps_[k - 1];
    base_[k] = base_[k - 1];
    base_[k] += steps_[k - 1].at(steps_[k - 1].duration()).values_only();
    base_[k] -= initial_[k - 1];
  }
}

double Sequence::duration() const { return starts_.back() + steps_.back().duration(); }

State Sequence::at(double t) const {
  // The first half-step still running at t; every earlier one is held at its final value.
  std::size_t first = 0;
  while (first + 1 < steps_.size() && t > starts_[first] + steps_[first].duration()) ++first;
  State s = base_[first];
  for (std::size_t k = first; k < steps_.size() && starts_[k] <= t; ++k) {
    const double T = steps_[k].duration();
    const double local = std::min(t - starts_[k], T);
    s.add_difference(local >= T ? steps_[k].at(T).values_only() : steps_[k].at(local), initial_[k]);
  }
  return s;
}

std::vector<double> Sequence::breakpoints() const {
  std::vector<double> b;
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    b.push_back(starts_[k]);
    b.push_back(starts_[k] + steps_[k].duration());
  }
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

Sequence make_walk(const robot::Robot& robot, Side first_support, const std::vector<Placement>& steps,
                   BoundarySolve solve) {
  ensure(!steps.empty(), "make_walk: no steps");
  std::vector<HalfStep> h;
  Side support = first_support;
  Placement support_pose{0, 0, 0};
  for (const Placement& step : steps) {
    h.emplace_back(robot, HalfStepKind::downward, support, support_pose, step, solve);
    const Placement landed = compose(support_pose, step);
    // The old support foot lifts from where it stands, seen from the landed foot.
    h.emplace_back(robot, HalfStepKind::upward, robot::other(support), landed,
                   relative(landed, support_pose), solve);
    support = robot::other(support);
    support_pose = landed;
  }
  return Sequence(std::move(h));
}

std::vector<Sample> sample(const robot::Robot& robot, const Sequence& seq, double dt, double t_begin,
                           double t_end) {
  if (t_end < 0) t_end = seq.duration();
  const std::size_t n = static_cast<std::size_t>(std::floor((t_end - t_begin) / dt + 1e-9));
  std::vector<Sample> out;
  out.reserve(n + 2);
  for (std::size_t i = 0; i <= n + 1; ++i) {
    double t = t_begin + static_cast<double>(i) * dt;
    if (i == n + 1) {
      if (t_end - out.back().t < 1e-9 * dt) break;
      t = t_end;
    }
    out.push_back(Sample{t, seq.at(t)});
  }
  baseline::solve_ik(robot, out);
  return out;
}

void solve_ik(const robot::Robot& robot, std::vector<Sample>& out) {
  // The waist and feet poses of every sample (cos and sin of their yaws vectorised across
  // samples), then the IK of each leg over all samples at once.
  std::vector<robot::YawPose> waists(out.size()), feet(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    waists[i].p = {out[i].state.com.x(), out[i].state.com.y(), robot.gait.waist_height};
    waists[i].yaw = out[i].state.waist_yaw;
  }
  robot::set_cos_sin(waists);
  std::vector<std::optional<robot::LegAngles>> legs(out.size());
  for (Side side : {Side::right, Side::left}) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Eigen::Vector4d& f = out[i].state.foot[static_cast<int>(side)];
      feet[i].p = f.head<3>();
      feet[i].yaw = f[3];
    }
    robot::set_cos_sin(feet);
    robot::flat_leg_ik(robot, side, waists, feet, legs);
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (legs[i]) robot::set_leg_angles(out[i].q, side, *legs[i]);
      else out[i].reachable = false;
    }
  }
}

std::vector<robot::BodyFrames> body_frames(const robot::Robot& robot, const std::vector<Sample>& samples) {
  std::vector<robot::BodyFrames> frames;
  frames.reserve(samples.size());
  // The waist at the constant waist height, as when this code was frozen (wpg::waist_pose now
  // reads the state's waist_z, which this code's half-steps leave at 0).
  for (const Sample& s : samples)
    frames.push_back(robot::body_frames(
        robot, robot::yaw_pose(s.state.com.x(), s.state.com.y(), robot.gait.waist_height, s.state.waist_yaw), s.q));
  return frames;
}

namespace {
// `frames_of(i)`: the body frames of sample i.
template <class Frames>
KinematicSummary summarise(const robot::Robot& robot, const robot::SelfCollision& collision,
                           const std::vector<Sample>& samples, bool stop_at_violation, Frames frames_of) {
  KinematicSummary k;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    if (!s.reachable) {
      k.reachable = false;
      if (stop_at_violation) return k;
      continue;
    }
    k.min_joint_margin = std::min(k.min_joint_margin, robot::joint_limit_distance(robot, s.q));
    k.min_self_distance = collision.min_distance(frames_of(i), k.min_self_distance);
    if (stop_at_violation && !k.feasible()) return k;
  }
  return k;
}
}  // namespace

Feasibility evaluate_feasibility(const robot::Robot& robot, const robot::SelfCollision& collision,
                                 const std::vector<Sample>& samples, const Margins& margins) {
  Feasibility f;
  f.samples = samples.size();
  // The body frames once, for both the self-collision distances and the multibody ZMP.
  const std::vector<robot::BodyFrames> frames = baseline::body_frames(robot, samples);
  const KinematicSummary k =
      summarise(robot, collision, samples, false, [&](std::size_t i) -> const robot::BodyFrames& { return frames[i]; });
  f.reachable = k.reachable;
  f.min_self_distance = k.min_self_distance;
  f.min_joint_margin = k.min_joint_margin;
  if (f.reachable && samples.size() >= 3) {
    const std::vector<Eigen::Vector2d> zmp = multibody_zmp(robot, samples, frames);
    double integral = 0, prev = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double d = (zmp[i] - samples[i].state.zmp).norm();
      f.max_zmp_deviation = std::max(f.max_zmp_deviation, d);
      if (i > 0) integral += 0.5 * (d * d + prev * prev) * (samples[i].t - samples[i - 1].t);
      prev = d;
    }
    f.mean_square_deviation = integral / (samples.back().t - samples.front().t);
  }
  f.sc_term = f.min_self_distance - margins.sc;
  f.jl_term = f.min_joint_margin - margins.jl;
  f.zd_term = margins.zd - f.max_zmp_deviation;
  f.vz_term = margins.vz - f.mean_square_deviation;
  f.f_sigma = f.reachable ? std::min({f.sc_term, f.jl_term, f.zd_term, f.vz_term})
                          : -std::numeric_limits<double>::infinity();
  return f;
}

}  // namespace footlab::planners::wpg::baseline
