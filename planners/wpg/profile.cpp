#include "planners/wpg/profile.hpp"

#include <algorithm>
#include <cmath>

namespace footlab::planners::wpg {

double inverse_smooth_profile(double c) {
  if (c <= 0) return 0;
  if (c >= 1) return 1;
  // Outer pieces: B = (3u)^3/6 for u <= 1/3, and B(u) = 1 - B(1 - u).
  if (c <= 1.0 / 6) return std::cbrt(6 * c) / 3;
  if (c >= 5.0 / 6) return 1 - std::cbrt(6 * (1 - c)) / 3;
  // Middle piece: B' >= 3/2 there, so Newton from u = 1/2 converges in a few steps; the
  // bracket [1/3, 2/3] keeps it inside.
  double u = 0.5;
  for (int i = 0; i < 30; ++i) {
    const Jet b = smooth_profile(u);
    const double next = std::clamp(u - (b.v - c) / b.d, 1.0 / 3, 2.0 / 3);
    if (next == u) break;
    u = next;
  }
  return u;
}

CubicShift::CubicShift(double a_, double b_, double t1_, double t2_)
    : a(a_), b(b_), t1(t1_), t2(t2_), inv_tau(1 / (t2_ - t1_)) {
  const double tau = t2 - t1;
  third_ = -12 * (b - a) / (tau * tau * tau);
}

Jet CubicShift::polynomial(double t) const {
  const double u = (t - t1) * inv_tau, h = b - a;
  return {a + h * (3 * u * u - 2 * u * u * u), h * (6 * u - 6 * u * u) * inv_tau,
          h * (6 - 12 * u) * (inv_tau * inv_tau)};
}

}  // namespace footlab::planners::wpg

namespace footlab::planners::wpg {

namespace {
// For nondecreasing t[0..m): the first index with t > x, and the first from `from` on with t >= x.
int first_after(const double* t, int m, double x) {
  int i = 0;
  while (i < m && t[i] <= x) ++i;
  return i;
}
int first_not_before(const double* t, int from, int m, double x) {
  while (from < m && t[from] < x) ++from;
  return from;
}
}  // namespace

[[gnu::target_clones("avx2", "default")]] void SmoothRamp::at_each(const double* t, int m, double* v, double* d, double* profile_v, double* profile_d) const {
  // at(t): a for t <= t_begin, b for t >= t_end, from_profile(profile(t)) between. From a copy
  // of *this, which the stores cannot alias (so that the loops vectorise).
  const SmoothRamp r = *this;
  const int begin = first_after(t, m, r.t_begin), end = first_not_before(t, begin, m, r.t_end);
  for (int i = 0; i < begin; ++i) v[i] = r.a, d[i] = 0;
  const double h = r.b - r.a;
  if (h == 0 && !profile_v && std::isfinite(r.inv_span)) {
    // Between equal ends (the waist yaw of an upward half-step, a swing without turn): with
    // h = +-0 and B, B' >= +0 finite, h B = h and h B' / span = h, so from_profile gives a + h
    // and h whatever B is.
    for (int i = begin; i < end; ++i) v[i] = r.a + h, d[i] = h;
  } else if (profile_v) {
    for (int i = begin; i < end; ++i) {
      const Jet s = r.profile(t[i]), j = r.from_profile(s);
      profile_v[i] = s.v, profile_d[i] = s.d, v[i] = j.v, d[i] = j.d;
    }
  } else {
    for (int i = begin; i < end; ++i) {
      const Jet j = r.from_profile(r.profile(t[i]));
      v[i] = j.v, d[i] = j.d;
    }
  }
  for (int i = end; i < m; ++i) v[i] = r.b, d[i] = 0;
}

[[gnu::target_clones("avx2", "default")]] void SmoothRamp::at_each_from_profile(const double* t, int m, const double* profile_v, const double* profile_d,
                                      double* v, double* d) const {
  // at(t, profile(t)) of a same_span ramp.
  const SmoothRamp r = *this;
  const int begin = first_after(t, m, r.t_begin), end = first_not_before(t, begin, m, r.t_end);
  for (int i = 0; i < begin; ++i) v[i] = r.a, d[i] = 0;
  for (int i = begin; i < end; ++i) {
    const Jet j = r.from_profile({profile_v[i], profile_d[i], 0});
    v[i] = j.v, d[i] = j.d;
  }
  for (int i = end; i < m; ++i) v[i] = r.b, d[i] = 0;
}

}  // namespace footlab::planners::wpg
