#pragma once
// The C^2 cubic operator F of §4.3.2 (eqs. 4.24-4.29) and the cubic ZMP shift of §4.2.1.
namespace footlab::planners::wpg {

// A value with its first and second time derivatives.
struct Jet {
  double v = 0, d = 0, dd = 0;
};

// The normalised profile B: [0, 1] -> [0, 1], the integral of the uniform quadratic B-spline
// on the knots 0, 1/3, 2/3, 1. A C^2 piecewise cubic with B(0) = 0, B(1) = 1, B' = B'' = 0 at
// both ends, monotone, and B(u) + B(1 - u) = 1. Constant outside [0, 1]. Inline, and only
// selects besides arithmetic (every piece computed, one kept: the same bits as branching on
// the piece), so that a loop of calls over samples vectorises (SmoothRamp::at_each).
inline Jet smooth_profile(double u) {
  // v = 3u in [0, 3]; B(v) = v^3/6, 1/2 - v^3/3 + 3v^2/2 - 3v/2, 1 - (3 - v)^3/6.
  const double v = 3 * u, w = 3 - v;
  const Jet first{v * v * v / 6, v * v / 2, v};
  const Jet middle{0.5 - v * v * v / 3 + 1.5 * v * v - 1.5 * v, -v * v + 3 * v - 1.5, -2 * v + 3};
  const Jet last{1 - w * w * w / 6, w * w / 2, -w};
  const bool in_first = v < 1, in_middle = v < 2;
  Jet j{in_first ? first.v : (in_middle ? middle.v : last.v), in_first ? first.d : (in_middle ? middle.d : last.d),
        in_first ? first.dd : (in_middle ? middle.dd : last.dd)};
  j.d *= 3;  // d/du = 3 d/dv
  j.dd *= 9;
  const bool below = u <= 0, above = u >= 1;
  return {below ? 0.0 : (above ? 1.0 : j.v), below || above ? 0.0 : j.d, below || above ? 0.0 : j.dd};
}
// The u in [0, 1] with B(u) = c, for c in [0, 1] (B is increasing).
double inverse_smooth_profile(double c);

// F(a, b) on [t_begin, t_end]: a + (b - a) B((t - t_begin) / (t_end - t_begin)), equal to a
// before and b after. Linear in (a, b) (4.27), between min(a, b) and max(a, b) (4.28),
// F(a, b)(t) = F(b, a)(t_begin + t_end - t) (4.29, with [0, T] as the interval), and C^2 on R.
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
  Jet inside(double t) const { return from_profile(profile(t)); }  // t_begin < t < t_end
  // B and its derivatives at t's point of the span, and the ramp from them: ramps with the same
  // span (same_span) share one B at each t, with the same bits as at(t).
  Jet profile(double t) const { return smooth_profile((t - t_begin) * inv_span); }
  Jet from_profile(const Jet& s) const {
    const double h = b - a;
    return {a + h * s.v, h * s.d * inv_span, h * s.dd * (inv_span * inv_span)};
  }
  Jet at(double t, const Jet& shared_profile) const {  // shared_profile: profile(t) of a same_span ramp
    if (t <= t_begin) return {a, 0, 0};
    if (t >= t_end) return {b, 0, 0};
    return from_profile(shared_profile);
  }
  bool same_span(const SmoothRamp& o) const { return t_begin == o.t_begin && t_end == o.t_end; }
  // at(t[i]).v and .d for the nondecreasing times t[0..m) into v and d, the same bits: the
  // samples before the span, in it (a loop over B that vectorises) and after it. `profile_v`
  // and `profile_d`, when given, receive B and B' inside the span (for a same_span ramp:
  // at_each_from_profile).
  void at_each(const double* t, int m, double* v, double* d, double* profile_v = nullptr,
               double* profile_d = nullptr) const;
  // The same from the B and B' that at_each of a same_span ramp stored for the same times.
  void at_each_from_profile(const double* t, int m, const double* profile_v, const double* profile_d, double* v,
                            double* d) const;

 private:
  double inv_span = 1;  // 1 / (t_end - t_begin), once for all samples
};

// The ZMP shift of §4.2.1: a third-degree polynomial from a at t1 to b at t2 with zero speed
// at both ends (C^1 only: its second derivative jumps at t1 and t2), constant outside.
struct CubicShift {
  double a = 0, b = 0, t1 = 0, t2 = 1;
  CubicShift() = default;
  CubicShift(double a_, double b_, double t1_, double t2_);
  Jet at(double t) const {
    if (t <= t1) return {a, 0, 0};
    if (t >= t2) return {b, 0, 0};
    return polynomial(t);
  }
  Jet polynomial(double t) const;  // the cubic itself, at any t (for one-sided limits at t1, t2)
  double third_derivative() const { return third_; }  // of the cubic (constant)

 private:
  double inv_tau = 1, third_ = 0;  // 1 / (t2 - t1) and the third derivative, once for all samples
};

}  // namespace footlab::planners::wpg
