#include "automata/stepping_model.hpp"

#include <charconv>
#include <cmath>

#include "support/error.hpp"

namespace footlab::automata {

Rational decimal_rational(double value) {
  char text[400];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed);
  if (ec != std::errc() || !std::isfinite(value)) throw InputError("decimal_rational", "not a finite number");
  std::string digits(text, end);
  std::size_t decimals = 0;
  if (const std::size_t dot = digits.find('.'); dot != std::string::npos) {
    decimals = digits.size() - dot - 1;
    digits.erase(dot, 1);
  }
  mpz_class den;
  mpz_ui_pow_ui(den.get_mpz_t(), 10, decimals);
  Rational r(mpz_class(digits), den);
  r.canonicalize();
  return r;
}

namespace {

// Nearest integer to a rational, ties away from zero.
mpz_class nearest(const Rational& v) {
  const Rational half(1, 2);
  const Rational shifted = v >= 0 ? Rational(v + half) : Rational(v - half);
  mpz_class q;
  mpz_tdiv_q(q.get_mpz_t(), shifted.get_num_mpz_t(), shifted.get_den_mpz_t());  // towards zero
  return q;
}

// theta in degrees (its shortest decimal) -> units of pi, rounded to a multiple of `step_deg`.
Rational model_angle(double theta_deg, const std::optional<Rational>& step_deg, double& rounding_deg) {
  Rational deg = decimal_rational(theta_deg);
  rounding_deg = 0;
  if (step_deg) {
    const Rational rounded = Rational(nearest(deg / *step_deg)) * *step_deg;
    rounding_deg = std::fabs(Rational(rounded - deg).get_d());
    deg = rounded;
  }
  Rational pi_units = deg / 180;
  pi_units.canonicalize();
  return pi_units;
}

void add_rows(const support::JsonField& rows, const char* side, std::size_t from, std::size_t to,
              const std::optional<Rational>& step_deg, SteppingCapabilities& caps) {
  const std::size_t n = rows.size();
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField row = rows[i];
    row.expect_array(3);
    TwoStepSequence seq;
    seq.from = from;
    seq.to = to;
    seq.x = row[0].as_double();
    seq.y = row[1].as_double();
    const double theta_deg = row[2].as_double();
    if (!std::isfinite(seq.x) || !std::isfinite(seq.y) || !std::isfinite(theta_deg)) row.fail("expected finite numbers");
    seq.theta = model_angle(theta_deg, step_deg, seq.theta_rounding_deg);
    seq.label = std::string(side) + "[" + std::to_string(i) + "]";
    caps.sequences.push_back(std::move(seq));
  }
}

}  // namespace

SteppingCapabilities stepping_from_model_json(const support::JsonField& root, std::optional<double> angle_resolution_deg) {
  root.expect_object();
  // Default: 10^-9 degree, below which the degrees of a MODEL.json are floating-point noise of
  // their conversion from radians (-29.999999999999996 is -30).
  std::optional<Rational> step_deg = Rational(1, 1'000'000'000);
  if (angle_resolution_deg) {
    const double d = *angle_resolution_deg;
    if (!(d > 0) || !std::isfinite(d)) throw InputError("--angle-resolution", "expected a number of degrees > 0");
    step_deg = decimal_rational(d);
    const Rational turns = Rational(360) / *step_deg;
    if (turns.get_den() != 1) throw InputError("--angle-resolution", "360 / delta must be an integer (delta = 360 / n)");
  }
  SteppingCapabilities caps;
  caps.source = "wpg-model";
  caps.postures = {Posture{"L", 0, 0, 0}, Posture{"R", 0, 0, 0}};
  add_rows(root["left"], "left", 0, 1, step_deg, caps);
  add_rows(root["right"], "right", 1, 0, step_deg, caps);
  caps.initial_posture = 0;
  caps.initial_theta = 0;
  return caps;
}

SteppingCapabilities read_capabilities(const std::filesystem::path& path, std::optional<double> angle_resolution_deg) {
  const support::Json doc = support::read_json_file(path);
  const support::JsonField root(doc, support::json_root_name(path));
  if (doc.is_object() && doc.contains("left")) return stepping_from_model_json(root, angle_resolution_deg);
  if (angle_resolution_deg)
    throw InputError("--angle-resolution", "only for a MODEL.json of wpg transitions (the angles of " + path.string() +
                                               " are rational multiples of pi already)");
  return stepping_from_json(root);
}

}  // namespace footlab::automata
