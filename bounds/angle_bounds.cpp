#include "bounds/angle_bounds.hpp"

#include <cmath>

namespace footlab::bounds {

std::string to_string(Assumption a) {
  switch (a) {
    case Assumption::none: return "none";
    case Assumption::alpha_arcsin_domain: return "E.7";
    case Assumption::alpha2_arcsin_domain: return "E.8";
    case Assumption::beta_arcsin_domain: return "F.5";
    case Assumption::delta_theta_range: return "G.11";
    case Assumption::input_domain: return "input";
  }
  return "none";
}

std::string describe(Assumption a) {
  switch (a) {
    case Assumption::none: return "all assumptions hold";
    case Assumption::alpha_arcsin_domain:
      return "(E.7) needs ||dL|| <= 2 l sin(lambda_min/2) (arcsin argument of alpha_max at most 1, so alpha <= pi/2)";
    case Assumption::alpha2_arcsin_domain:
      return "(E.8) needs 2 sin(alpha_max/2) / cos(gamma_max) <= 1";
    case Assumption::beta_arcsin_domain:
      return "(F.5) needs sin(lambda_max/2) - ||dL||/(2l) >= -1 (arcsin argument of beta_max)";
    case Assumption::delta_theta_range:
      return "(G.11) needs cos(gamma_max) / (2 cos(gamma_max) - 1) * |dtheta| <= pi";
    case Assumption::input_domain: return "||dL|| and |dtheta| must be finite and ||dL|| >= 0";
  }
  return "";
}

AngleBoundConstants::AngleBoundConstants(const Parameters& params)
    : p(params),
      alpha_denominator(2 * params.l * std::sin(params.lambda_min / 2)),
      cos_gamma_max(std::cos(params.gamma_max)),
      sin_half_lambda_max(std::sin(params.lambda_max / 2)),
      cos_half_lambda_max(std::cos(params.lambda_max / 2)),
      delta_theta_factor(std::cos(params.gamma_max) / (4 * std::cos(params.gamma_max) - 2)),
      delta_theta_limit(kPi * (2 * std::cos(params.gamma_max) - 1) / std::cos(params.gamma_max)),
      knee_axis_distance(params.l * std::cos(params.lambda_min / 2)) {}

double AngleBounds::alpha_max() const { return std::asin(alpha_argument); }
double AngleBounds::beta_max(double lambda_max) const { return lambda_max / 2 - std::asin(beta_argument); }

AngleBounds angle_bounds(const AngleBoundConstants& c, double dL, double dtheta) {
  AngleBounds a;
  const double t = std::fabs(dtheta);
  if (!(std::isfinite(dL) && dL >= 0 && std::isfinite(t))) {
    a.record(Assumption::input_domain);
    return a;
  }
  // Every assumption is checked (so that a report can name all that fail); the bounds are
  // computed only when all hold.
  const double alpha_argument = dL / c.alpha_denominator;  // (E.7)
  if (alpha_argument > 1) a.record(Assumption::alpha_arcsin_domain);
  // 2 sin(asin(u)/2) = sqrt(2 - 2 sqrt(1 - u^2)) = u sqrt(2 / (1 + sqrt(1 - u^2))) for u in
  // [0, 1]: the chord of (4.46) and (4.47) without trigonometric calls and without cancellation.
  auto chord_of_arcsin = [](double u) { return u * std::sqrt(2 / (1 + std::sqrt(1 - u * u))); };
  const double alpha1 = alpha_argument > 1 ? 2.0 : chord_of_arcsin(alpha_argument);  // (4.46), (E.9)
  const double alpha2_argument = alpha1 / c.cos_gamma_max;  // (E.8)
  if (alpha2_argument > 1) a.record(Assumption::alpha2_arcsin_domain);
  const double beta_argument = c.sin_half_lambda_max - dL / (2 * c.p.l);  // (F.5)
  if (beta_argument < -1) a.record(Assumption::beta_arcsin_domain);
  if (t > c.delta_theta_limit) a.record(Assumption::delta_theta_range);  // (G.11)
  if (!a.valid) return a;

  a.alpha_argument = alpha_argument;
  a.alpha1 = alpha1;
  a.alpha2 = chord_of_arcsin(alpha2_argument);  // (4.47)
  a.beta_argument = beta_argument;
  // (4.48): 2 sin(beta_max/2) is the chord between the unit vectors at angles lambda_max/2 and
  // asin(w), w = beta_argument (beta_max lies in [0, pi) because lambda_max/2 < pi/2):
  // chord^2 = (cos(lambda_max/2) - sqrt(1 - w^2))^2 + (sin(lambda_max/2) - w)^2.
  const double sine_gap = dL / (2 * c.p.l);  // sin(lambda_max/2) - w
  const double cos_w = std::sqrt(1 - beta_argument * beta_argument);
  const double cosine_gap = sine_gap * (beta_argument + c.sin_half_lambda_max) / (c.cos_half_lambda_max + cos_w);
  a.beta = std::sqrt(cosine_gap * cosine_gap + sine_gap * sine_gap);
  a.delta_theta = 2 * std::sin(c.delta_theta_factor * t);  // (4.49), (G.11)
  return a;
}

}  // namespace footlab::bounds
