#include "planners/wpg/lipm.hpp"

#include <cmath>

#include "support/error.hpp"

namespace footlab::planners::wpg {

double Pendulum::omega() const { return std::sqrt(g / z_c); }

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

namespace {
// S(u) and its derivatives (Horner).
[[gnu::always_inline]] inline ComAxis::Septic septic(double u) {
  return {u * u * u * u * (35 + u * (-84 + u * (70 - 20 * u))),
          u * u * u * (140 + u * (-420 + u * (420 - 140 * u))),
          u * u * (420 + u * (-1680 + u * (2100 - 840 * u))),
          u * (840 + u * (-5040 + u * (8400 - 4200 * u))),
          840 + u * (-10080 + u * (25200 - 16800 * u))};
}
}  // namespace

ComAxis::Basis ComAxis::basis(double t) const {
  const int phase = t < zmp_.t1 ? 0 : (t < zmp_.t2 ? 1 : 2);
  if (at_rest_) {  // no exponential in the at-rest form; S only inside the shift
    if (t <= zmp_.t1 || t >= zmp_.t2) return {phase, 1, 0, {}};
    return {phase, 1, 0, septic((t - zmp_.t1) * inv_tau_)};
  }
  const double e = std::exp(omega_ * (t - phase_start_[phase])), ei = 1 / e;
  return {phase, 0.5 * (e + ei), 0.5 * (e - ei), {}};
}

Jet ComAxis::com(double t) const { return com(t, basis(t)); }

Jet ComAxis::com(double t, const Basis& hy) const {
  if (at_rest_) return rest_com(t, hy.septic);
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

Jet ComAxis::rest_com(double t, const Septic& s) const {
  if (t <= zmp_.t1) return {zmp_.a, 0, 0};
  if (t >= zmp_.t2) return {zmp_.b, 0, 0};
  return rest_com_inside(s);
}

Jet ComAxis::rest_zmp(double t, const Septic& s) const {
  if (t <= zmp_.t1) return {zmp_.a, 0, 0};
  if (t >= zmp_.t2) return {zmp_.b, 0, 0};
  return rest_zmp_inside(s);
}

[[gnu::always_inline]] inline Jet ComAxis::rest_com_inside(const Septic& s) const {
  const double h = zmp_.b - zmp_.a, k = inv_tau_;
  return {zmp_.a + h * s.s, h * s.d1 * k, h * s.d2 * (k * k)};
}

[[gnu::always_inline]] inline Jet ComAxis::rest_zmp_inside(const Septic& s) const {
  // p = x - x''/w^2 (4.1), and its derivatives from those of x.
  const double h = zmp_.b - zmp_.a, k = inv_tau_, k2 = k * k, c = inv_w2_ * k2;
  return {zmp_.a + h * (s.s - c * s.d2), h * k * (s.d1 - c * s.d3), h * k2 * (s.d2 - c * s.d4)};
}

[[gnu::target_clones("avx2", "default")]] void ComAxis::rest_at_each(const double* t, int m, double* v, double* d, double* dd, double* p) const {
  if (!at_rest_) throw InternalError("ComAxis::rest_at_each: not at rest");
  // basis(t) and rest_com, rest_zmp: a for t <= t1, b for t >= t2, S((t - t1)/(t2 - t1)) between.
  int begin = 0;
  while (begin < m && t[begin] <= zmp_.t1) ++begin;
  int end = begin;
  while (end < m && t[end] < zmp_.t2) ++end;
  // A copy of *this: the stores below cannot alias its members, so the loop vectorises.
  const ComAxis axis = *this;
  const double a = zmp_.a, b = zmp_.b, t1 = zmp_.t1, k = inv_tau_;
  for (int i = 0; i < begin; ++i) v[i] = a, d[i] = 0, dd[i] = 0, p[i] = a;
  for (int i = begin; i < end; ++i) {
    const Septic s = septic((t[i] - t1) * k);
    const Jet c = axis.rest_com_inside(s);
    v[i] = c.v, d[i] = c.d, dd[i] = c.dd, p[i] = axis.rest_zmp_inside(s).v;
  }
  for (int i = end; i < m; ++i) v[i] = b, d[i] = 0, dd[i] = 0, p[i] = b;
}

}  // namespace footlab::planners::wpg
