#pragma once
// sin and cos without a library call, for the yaws of sampled trajectories (§4.2: the waist and
// the flat feet): inline, and only selects besides arithmetic, so that a loop of calls
// vectorises (like polynomial_atan2.hpp). Within 2 representable doubles of std::sin and
// std::cos for |x| < 2^20, except within ~1e-16 of their zeros, where the absolute error stays
// below 1e-30 (tests/planners/robot/polynomial_sincos_test.cpp); sin(-0) is +0.
#include <bit>
#include <cstdint>

namespace footlab::planners::robot {

struct SinCos {
  double sin, cos;
};

// x = k pi/2 + r with k = round(2x / pi) and |r| <= pi/4 (up to rounding), r by Cody and Waite's
// reduction with pi/2 split in three parts (the first two of 33 bits, so k p1 and k p2 are
// exact for |k| < 2^20); then the minimax polynomials of fdlibm's __kernel_sin and
// __kernel_cos on [-pi/4, pi/4], and the quadrant k mod 4 selects and negates them.
inline SinCos polynomial_sincos(double x) {
  constexpr double two_over_pi = 0.63661977236758138;
  constexpr double pio2_1 = 1.57079632673412561417e+00, pio2_2 = 6.07710050630396597660e-11,
                   pio2_3 = 2.02226624871116645580e-21;
  constexpr double round_magic = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const double shifted = x * two_over_pi + round_magic;
  const double k = shifted - round_magic;
  // The low bits of `shifted` hold k in two's complement (1.5 * 2^52 is a multiple of 4).
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) & 3;
  const double r = ((x - k * pio2_1) - k * pio2_2) - k * pio2_3;
  const double z = r * r;
  const double s = r + r * z * (-1.66666666666666324348e-01 +
                                z * (8.33333333332248946124e-03 +
                                     z * (-1.98412698298579493134e-04 +
                                          z * (2.75573137070700676789e-06 +
                                               z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double cz = z * (4.16666666666666019037e-02 +
                         z * (-1.38888888888741095749e-03 +
                              z * (2.48015872894767294178e-05 +
                                   z * (-2.75573143513906633035e-07 +
                                        z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double hz = 0.5 * z, w = 1 - hz;
  const double c = w + (((1 - w) - hz) + z * cz);
  // sin x = (s, c, -s, -c)[k mod 4], cos x = (c, -s, -c, s)[k mod 4].
  const bool odd = (quadrant & 1) != 0;
  const double sin_abs = odd ? c : s, cos_abs = odd ? s : c;
  return {(quadrant & 2) != 0 ? -sin_abs : sin_abs, ((quadrant + 1) & 2) != 0 ? -cos_abs : cos_abs};
}

}  // namespace footlab::planners::robot
