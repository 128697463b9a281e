#pragma once
// atan2 without a library call, for the inverse kinematics of sampled trajectories (§4.2):
// inline, and only selects besides arithmetic, so that a loop of calls vectorises (given
// -fno-trapping-math, which lets the compiler compute both sides of a select). Within 2
// representable doubles of std::atan2 (tests/planners/robot/polynomial_atan2_test.cpp).
#include <cmath>

namespace footlab::planners::robot {

// The angle of (x, y) in [-pi, pi], like std::atan2, for finite (x, y) other than (0, 0).
//
// With a = |y|, b = |x|, the angle of (b, a) in [0, pi/2] is C + atan(t) with |t| <= tan(pi/8):
//   a <= tan(pi/8) b:            C = 0,    t = a / b
//   a >= b / tan(pi/8):          C = pi/2, t = -b / a
//   otherwise (within pi/8 of pi/4): C = pi/4, t = (a - b) / (a + b)
// (angle addition), then x < 0 reflects it to pi - angle and y < 0 negates it. atan(t) =
// t + t s P(s), s = t^2, with P the degree-10 polynomial interpolating (atan(sqrt s) - sqrt s) /
// s^(3/2) at the 11 Chebyshev nodes of [0, 0.4143^2] (computed in long double): within 0.64
// ulp of atan on |t| <= 0.4143. The constants C are split in a double and its remainder.
inline double polynomial_atan2(double y, double x) {
  constexpr double tan_pi_8 = 0.41421356237309503;
  constexpr double pi_4 = 0.78539816339744828, pi_4_lo = 3.061616997868383e-17;
  constexpr double pi_2 = 1.5707963267948966, pi_2_lo = 6.123233995736766e-17;
  constexpr double pi = 3.1415926535897931, pi_lo = 1.2246467991473532e-16;
  constexpr double pi3_4 = 2.3561944901923448, pi3_4_lo = 9.184850993605148e-17;
  const double a = std::abs(y), b = std::abs(x);
  const bool low = a <= tan_pi_8 * b, high = b <= tan_pi_8 * a;
  const double num = low ? a : (high ? -b : a - b);
  const double den = low ? b : (high ? a : a + b);
  const double t = num / den, s = t * t;
  // P by Estrin's scheme (pairs, then pairs of pairs): a shorter dependency chain than Horner's.
  const double s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
  const double p01 = -0.33333333333333331 + 0.19999999999995491 * s;
  const double p23 = -0.14285714284661147 + 0.11111111014869499 * s;
  const double p45 = -0.090909045635450617 + 0.076921828691122712 * s;
  const double p67 = -0.0666450708238783 + 0.058581120829514471 * s;
  const double p89 = -0.050852615626841909 + 0.039226332007752412 * s;
  const double p = (p01 + p23 * s2) + (p45 + p67 * s2) * s4 + (p89 - 0.019170480380962366 * s2) * s8;
  const double atan_t = t + t * s * p;
  const bool reflect = x < 0;
  const double c_hi = low ? (reflect ? pi : 0) : (high ? pi_2 : (reflect ? pi3_4 : pi_4));
  const double c_lo = low ? (reflect ? pi_lo : 0) : (high ? pi_2_lo : (reflect ? pi3_4_lo : pi_4_lo));
  const double angle = c_hi + (c_lo + (reflect ? -atan_t : atan_t));
  return std::copysign(angle, y);
}

}  // namespace footlab::planners::robot
