#pragma once
// The half-step generator's sampling and f_sigma as they were before the batch sampling (commit
// 068dd43: planners/wpg/{profile,lipm,half_step,sequence,sampling,feasibility}), kept verbatim,
// only as the baseline that bench_planners_wpg measures beside the current code and that
// tests/planners/wpg/sampling_equivalence_test.cpp compares it with. The types that did not
// change (State, Sample, Placement, Jet, CubicShift, Margins, Feasibility, ...) are wpg's own.
#include <array>
#include <vector>

#include "planners/wpg/feasibility.hpp"

namespace footlab::planners::wpg::baseline {

struct SmoothRamp {
  double a = 0, b = 0, t_begin = 0, t_end = 1;
  SmoothRamp() = default;
  SmoothRamp(double a_, double b_, double begin, double end)
      : a(a_), b(b_), t_begin(begin), t_end(end), inv_span(1 / (end - begin)) {}
  Jet at(double t) const {  // inline: most samples fall before or after the ramp
    if (t <= t_begin) return {a, 0, 0};
    if (t >= t_end) return {b, 0, 0};
    return inside(t);
  }
  Jet inside(double t) const;  // t_begin < t < t_end

 private:
  double inv_span = 1;  // 1 / (t_end - t_begin), once for all samples
};

class ComAxis {
 public:
  // The unique C^2 CoM with x(0) = p(0) = a and x'(0) = v0 (eqs. 4.17-4.20).
  ComAxis(Pendulum pendulum, CubicShift zmp, double T, double v0);

  // The boundary condition x(T) = p(T) = b (eqs. 4.13-4.14). x(T) is affine in x'(0):
  // x(T) = x(T)|_{v0=0} + v0 sinh(wT)/w, so v0 has a closed form.
  static ComAxis closed_form(Pendulum pendulum, CubicShift zmp, double T);
  // The thesis's method: a dichotomy on x'(0), x(T) being increasing in it; runs until the
  // bracket cannot shrink in floating point. `iterations` receives the count.
  static ComAxis dichotomy(Pendulum pendulum, CubicShift zmp, double T, int* iterations = nullptr);
  // At rest at both ends: the CoM moves from zmp.a to zmp.b on [zmp.t1, zmp.t2] by the septic
  // S, and the ZMP is Z(CoM) (see above); `zmp` only gives a, b, t1, t2.
  static ComAxis at_rest(Pendulum pendulum, CubicShift zmp, double T);
  bool is_at_rest() const { return at_rest_; }
  double final_velocity() const { return com(T_).d; }

  double initial_velocity() const { return v0_; }
  double duration() const { return T_; }
  Jet com(double t) const;  // t in [0, T]
  // The phase containing t and cosh, sinh of w (t - phase start): the same for two axes with
  // the same pendulum and phase times, so one exp serves both (HalfStep::at).
  struct Hyperbolic {
    int phase;
    double cosh, sinh;
  };
  Hyperbolic hyperbolic(double t) const;
  Jet com(double t, const Hyperbolic& h) const;
  bool same_phases(const ComAxis& o) const { return omega_ == o.omega_ && phase_start_ == o.phase_start_; }
  Jet zmp(double t) const { return at_rest_ ? rest_zmp(t) : zmp_.at(t); }
  // The thesis's cubic from a to b on [t1, t2] (in the at-rest form: its end points only).
  const CubicShift& zmp_shift() const { return zmp_; }

 private:
  ComAxis() = default;
  Jet rest_com(double t) const;
  Jet rest_zmp(double t) const;
  Pendulum pendulum_;
  CubicShift zmp_;
  double T_ = 0, v0_ = 0, omega_ = 0, inv_w2_ = 0;  // inv_w2_ = 1 / w^2, once for all samples
  bool at_rest_ = false;
  double inv_tau_ = 0;  // at rest: 1 / (t2 - t1)
  // Homogeneous part x - r at the start of phase i: h and h'/w.
  std::array<double, 3> phase_start_{}, h_{}, hd_{};
};

class HalfStep {
 public:
  // `support_pose`: the support foot in the world; `ground`: the swing foot's ground placement
  // in the support foot's frame.
  HalfStep(const robot::Robot& robot, HalfStepKind kind, Side support, Placement support_pose,
           Placement ground, BoundarySolve solve = BoundarySolve::at_rest);

  HalfStepKind kind() const { return kind_; }
  Side support() const { return support_; }
  const Placement& support_pose() const { return support_pose_; }
  const Placement& ground() const { return ground_; }
  double duration() const { return T_; }
  const ComAxis& com_x() const { return com_x_; }  // in the support foot's frame
  const ComAxis& com_y() const { return com_y_; }

  // The world-frame state at t in [0, T].
  State at(double t) const;
  // The swing foot leaves the ground at lift_off() (upward) or touches it at landing()
  // (downward); it moves horizontally only on [horizontal_begin(), horizontal_end()], where it
  // is at least h_clear above the floor.
  double swing_begin() const { return swing_z_.t_begin; }
  double swing_end() const { return swing_z_.t_end; }
  double horizontal_begin() const { return swing_x_.t_begin; }
  double horizontal_end() const { return swing_x_.t_end; }

 private:
  HalfStepKind kind_;
  Side support_;
  Placement support_pose_, ground_;
  double T_, cos_yaw_ = 1, sin_yaw_ = 0;
  ComAxis com_x_, com_y_;
  SmoothRamp waist_yaw_, swing_x_, swing_y_, swing_yaw_, swing_z_;
};

class Sequence {
 public:
  Sequence() = default;
  explicit Sequence(std::vector<HalfStep> half_steps);  // raw: every overlap 0

  std::size_t size() const { return steps_.size(); }
  const HalfStep& half_step(std::size_t k) const { return steps_[k]; }
  const std::vector<double>& overlaps() const { return overlaps_; }  // size() - 1 of them
  // Delta_k, between half-steps k and k+1; InternalError outside [0, T].
  void set_overlap(std::size_t k, double delta);
  double start(std::size_t k) const { return starts_[k]; }
  double duration() const;

  State at(double t) const;
  // Times where some half-step begins or ends. In the thesis's form x' jumps there (x'(0),
  // x'(T) are not zero, §4.2.1), so Z holds only on each open piece between them; at rest the
  // sequence is C^2 across them.
  std::vector<double> breakpoints() const;

 private:
  void update();
  std::vector<HalfStep> steps_;
  std::vector<double> overlaps_, starts_;
  std::vector<State> base_;  // f_1(0) + sum_{j<k} (f_j(T) - f_j(0)), values only
  std::vector<State> initial_;  // f_k(0), values only
};

// A walk: transitions <Q_s, (x, y, theta), Q_s'> (§5.1.1), each a downward half-step followed by
// an upward one, each step in the current support foot's frame. The walk starts in the
// via-point posture on `first_support` with that foot at the world origin.
Sequence make_walk(const robot::Robot& robot, Side first_support, const std::vector<Placement>& steps,
                   BoundarySolve solve = BoundarySolve::at_rest);

// Samples at t_begin, t_begin + dt, ... and always the end time t_end (< 0: the duration).
std::vector<Sample> sample(const robot::Robot& robot, const Sequence& seq, double dt,
                           double t_begin = 0, double t_end = -1);
// The joint angles q (and `reachable`) of samples whose states are set, by the flat-foot IK.
void solve_ik(const robot::Robot& robot, std::vector<Sample>& samples);


std::vector<robot::BodyFrames> body_frames(const robot::Robot& robot, const std::vector<Sample>& samples);
Feasibility evaluate_feasibility(const robot::Robot& robot, const robot::SelfCollision& collision,
                                 const std::vector<Sample>& samples, const Margins& margins = {});

}  // namespace footlab::planners::wpg::baseline
