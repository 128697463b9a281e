#include "planners/wpg/profile.hpp"

#include <algorithm>
#include <cmath>

namespace footlab::planners::wpg {

Jet smooth_profile(double u) {
  if (u <= 0) return {0, 0, 0};
  if (u >= 1) return {1, 0, 0};
  // v = 3u in [0, 3]; B(v) = v^3/6, 1/2 - v^3/3 + 3v^2/2 - 3v/2, 1 - (3 - v)^3/6.
  const double v = 3 * u;
  Jet j;
  if (v < 1) {
    j = {v * v * v / 6, v * v / 2, v};
  } else if (v < 2) {
    j = {0.5 - v * v * v / 3 + 1.5 * v * v - 1.5 * v, -v * v + 3 * v - 1.5, -2 * v + 3};
  } else {
    const double w = 3 - v;
    j = {1 - w * w * w / 6, w * w / 2, -w};
  }
  j.d *= 3;   // d/du = 3 d/dv
  j.dd *= 9;
  return j;
}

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
