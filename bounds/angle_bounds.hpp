#pragma once
// The angle bounds (4.46)-(4.49) of §4.3.3, proved in Appendices E, F and G, each with the
// assumptions its proof makes. An input outside them is reported, never computed silently.
#include <string>

#include "bounds/parameters.hpp"

namespace footlab::bounds {

// The assumptions of Appendices E-G that can be checked from (||dL||, |dtheta|) and the parameters.
enum class Assumption {
  none,
  // (E.7): ||dL|| <= 2 l sin(lambda_min/2), the arcsin argument of alpha_max; it also gives the
  // proof's "alpha in [0, pi/2]" (the angle between L and L + dL is below pi/2 when ||dL|| < ||L||).
  alpha_arcsin_domain,
  // (E.8): 2 sin(alpha_max/2) / cos(gamma_max) <= 1, the arcsin argument of (4.47).
  alpha2_arcsin_domain,
  // (F.5): sin(lambda_max/2) - ||dL||/(2l) >= -1, the arcsin argument of beta_max.
  beta_arcsin_domain,
  // (G.11): cos(gamma_max) / (2 cos(gamma_max) - 1) |dtheta| <= pi.
  delta_theta_range,
  // The inputs themselves: ||dL|| >= 0 and |dtheta| finite.
  input_domain,
};

std::string to_string(Assumption a);         // short identifier, e.g. "E.8"
std::string describe(Assumption a);          // the inequality in words

// 2 sin(psi/2) is the displacement of a point at distance 1 from the axis of a rotation by psi;
// §4.3.3 bounds these "chord factors" rather than the angles themselves.
struct AngleBounds {
  double alpha_argument = 0;  // ||dL|| / (2 l sin(lambda_min/2)): alpha_max = arcsin of it  (E.7)
  double alpha1 = 0;     // bound on |2 sin(alpha_1/2)| = 2 sin(alpha_max/2)                 (4.46)
  double alpha2 = 0;     // bound on |2 sin(alpha_2/2)| = 2 sin(asin(2 sin(alpha_max/2)/cos gamma_max)/2)  (4.47)
  double beta_argument = 0;  // sin(lambda_max/2) - ||dL||/(2l)                            (F.5)
  double beta = 0;       // bound on |2 sin(|beta|/2)| = 2 sin(beta_max/2)                   (4.48)
  double delta_theta = 0;  // bound on |2 sin(|dtheta'|/2)| = 2 sin(cos g/(4 cos g - 2) |dtheta|)  (4.49)
  bool valid = true;
  Assumption failed = Assumption::none;  // the first assumption that fails (valid == false)
  unsigned failures = 0;                 // bit (1 << int(a)) for every assumption a that fails
  bool fails(Assumption x) const { return failures & (1u << static_cast<int>(x)); }
  void record(Assumption x) {
    if (valid) failed = x;
    valid = false;
    failures |= 1u << static_cast<int>(x);
  }

  // The angles themselves, for reports (the bounds above avoid trigonometric calls).
  double alpha_max() const;                        // (E.7)
  double beta_max(double lambda_max) const;        // (F.5)
};

// Constants of the parameters that every evaluation uses (precomputed once: the bounds are
// evaluated ~10^7 times per second by the covering search).
struct AngleBoundConstants {
  explicit AngleBoundConstants(const Parameters& p);
  Parameters p;
  double alpha_denominator;  // 2 l sin(lambda_min/2)
  double cos_gamma_max;
  double sin_half_lambda_max;
  double cos_half_lambda_max;
  double delta_theta_factor;  // cos g / (4 cos g - 2), of (4.49)
  double delta_theta_limit;   // largest |dtheta| with cos g / (2 cos g - 1) |dtheta| <= pi  (G.11)
  double knee_axis_distance;  // l cos(lambda_min/2): the knee's largest distance to the hip-ankle axis
};

AngleBounds angle_bounds(const AngleBoundConstants& c, double dL, double dtheta);
inline AngleBounds angle_bounds(const Parameters& p, double dL, double dtheta) {
  return angle_bounds(AngleBoundConstants(p), dL, dtheta);
}

}  // namespace footlab::bounds
