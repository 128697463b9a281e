#pragma once
// The linear inverted pendulum (eqs. 4.1-4.3) along one horizontal axis, for the three-phase
// ZMP of a half-step (§4.2.1): p = a on [0, t1], a shift on [t1, t2], p = b on [t2, T].
//
// The thesis's form: the shift is a cubic and the CoM is (4.4) on each phase:
// x = r + V cosh(w s) + W sinh(w s), w = sqrt(g/z_c), with the polynomial particular solution
// r = p + p''/w^2, glued C^1 (hence C^2, since x'' = w^2 (x - p) and p is continuous) across
// t1 and t2; x'(0) is set so that x(T) = b, and x'(0), x'(T) are not zero (§4.2.1 neglects them).
//
// At rest (ours, the default): x'(0) = x'(T) = 0 exactly. With p constant on [0, t1] and
// [t2, T] the CoM is then at rest at a, resp. b, on those phases, so all of its motion is in
// the shift: x = a + (b - a) S(u), u = (t - t1)/(t2 - t1), S the septic rest-to-rest polynomial
// (S, S', S'', S''' are 0 at u = 0 and 1 at u = 1 for S, 0 for the others), and the ZMP is
// p = Z(x) = x - x''/w^2, a polynomial of degree 7 from a to b with p' = 0 at t1 and t2. The
// CoM is C^3 on R once held constant, so a sequence of such half-steps is C^2 everywhere and
// (4.23) holds across every junction. The ZMP leaves [a, b] during the shift (the pendulum
// must be pushed back to start and held to stop): by (b - a) times max(S''/(w tau)^2 - S) -
// 0.53 for w tau = 3.5 - which is why the shift must last a few time constants 1/w.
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
  // At rest at both ends: the CoM moves from zmp.a to zmp.b on [zmp.t1, zmp.t2] by the septic
  // S, and the ZMP is Z(CoM) (see above); `zmp` only gives a, b, t1, t2.
  static ComAxis at_rest(Pendulum pendulum, CubicShift zmp, double T);
  bool is_at_rest() const { return at_rest_; }
  double final_velocity() const { return com(T_).d; }

  double initial_velocity() const { return v0_; }
  double duration() const { return T_; }
  Jet com(double t) const;  // t in [0, T]
  // S(u) = 35u^4 - 84u^5 + 70u^6 - 20u^7 and its derivatives S' .. S'''' (the at-rest form).
  struct Septic {
    double s = 0, d1 = 0, d2 = 0, d3 = 0, d4 = 0;
  };
  // What the CoM and ZMP at t take from t alone: the phase containing t and cosh, sinh of
  // w (t - phase start), or at rest S and its derivatives at u (t1 < t < t2). The same for two
  // axes with the same pendulum and phase times, so one exp (or one S) serves both, and at rest
  // the same S serves the CoM and the ZMP (HalfStep::at).
  struct Basis {
    int phase;
    double cosh, sinh;
    Septic septic;
  };
  Basis basis(double t) const;
  Jet com(double t, const Basis& b) const;
  Jet zmp(double t, const Basis& b) const { return at_rest_ ? rest_zmp(t, b.septic) : zmp_.at(t); }
  bool same_phases(const ComAxis& o) const {
    return omega_ == o.omega_ && phase_start_ == o.phase_start_ && at_rest_ == o.at_rest_ && inv_tau_ == o.inv_tau_;
  }
  Jet zmp(double t) const { return zmp(t, basis(t)); }
  // At rest only: com(t) into v, d, dd and zmp(t).v into p for the nondecreasing times t[0..m),
  // the same bits; over the shift a loop over S that vectorises.
  void rest_at_each(const double* t, int m, double* v, double* d, double* dd, double* p) const;
  // The thesis's cubic from a to b on [t1, t2] (in the at-rest form: its end points only).
  const CubicShift& zmp_shift() const { return zmp_; }

 private:
  ComAxis() = default;
  Jet rest_com(double t, const Septic& s) const;
  Jet rest_zmp(double t, const Septic& s) const;
  Jet rest_com_inside(const Septic& s) const;  // t1 < t < t2
  Jet rest_zmp_inside(const Septic& s) const;
  Pendulum pendulum_;
  CubicShift zmp_;
  double T_ = 0, v0_ = 0, omega_ = 0, inv_w2_ = 0;  // inv_w2_ = 1 / w^2, once for all samples
  bool at_rest_ = false;
  double inv_tau_ = 0;  // at rest: 1 / (t2 - t1)
  // Homogeneous part x - r at the start of phase i: h and h'/w.
  std::array<double, 3> phase_start_{}, h_{}, hd_{};
};

}  // namespace footlab::planners::wpg
