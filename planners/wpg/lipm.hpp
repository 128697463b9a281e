#pragma once
// The linear inverted pendulum (eqs. 4.1-4.3) along one horizontal axis, for the three-phase
// ZMP of a half-step (§4.2.1): p = a on [0, t1], the cubic shift on [t1, t2], p = b on
// [t2, T]. The CoM is (4.4) on each phase: x = r + V cosh(w s) + W sinh(w s), w = sqrt(g/z_c),
// with the polynomial particular solution r = p + p''/w^2, glued C^1 (hence C^2, since
// x'' = w^2 (x - p) and p is continuous) across t1 and t2.
#include <array>

#include "planners/wpg/profile.hpp"

namespace footlab::planners::wpg {

struct Pendulum {
  double z_c = 0.8, g = 9.81;
  double omega() const;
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
  Jet zmp(double t) const { return zmp_.at(t); }
  const CubicShift& zmp_shift() const { return zmp_; }

 private:
  Pendulum pendulum_;
  CubicShift zmp_;
  double T_, v0_, omega_, inv_w2_;  // inv_w2_ = 1 / w^2, once for all samples
  // Homogeneous part x - r at the start of phase i: h and h'/w.
  std::array<double, 3> phase_start_{}, h_{}, hd_{};
};

}  // namespace footlab::planners::wpg
