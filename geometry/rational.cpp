#include "geometry/rational.hpp"

#include <cmath>
#include <sstream>

#include "support/error.hpp"

namespace footlab::geometry {

namespace {

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// A decimal with optional sign, fraction and exponent, parsed exactly.
bool parse_decimal(const std::string& text, Rational& out) {
  std::string s = text;
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s = s.substr(1);
  }
  long exponent = 0;
  if (auto e = s.find_first_of("eE"); e != std::string::npos) {
    std::string exp_text = s.substr(e + 1);
    s = s.substr(0, e);
    bool exp_negative = false;
    if (!exp_text.empty() && (exp_text[0] == '-' || exp_text[0] == '+')) {
      exp_negative = exp_text[0] == '-';
      exp_text = exp_text.substr(1);
    }
    // Exponents up to 1000: a coordinate of 10^999999 would be 415 kB of digits, and exact
    // predicates on thousands of them would not finish.
    if (!all_digits(exp_text) || exp_text.size() > 4) return false;
    exponent = std::stol(exp_text) * (exp_negative ? -1 : 1);
    if (std::labs(exponent) > 1000) return false;
  }
  std::string int_part = s, frac_part;
  if (auto dot = s.find('.'); dot != std::string::npos) {
    int_part = s.substr(0, dot);
    frac_part = s.substr(dot + 1);
  }
  if (int_part.empty() && frac_part.empty()) return false;
  if (!int_part.empty() && !all_digits(int_part)) return false;
  if (!frac_part.empty() && !all_digits(frac_part)) return false;
  mpz_class numerator(int_part + frac_part, 10);
  exponent -= static_cast<long>(frac_part.size());
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(exponent)));
  out = exponent >= 0 ? Rational(numerator * power) : Rational(numerator, power);
  out.canonicalize();
  if (negative) out = -out;
  return true;
}

}  // namespace

Rational parse_rational(const std::string& text, const std::string& where) {
  if (auto slash = text.find('/'); slash != std::string::npos) {
    std::string num = text.substr(0, slash), den = text.substr(slash + 1);
    std::string num_digits = (!num.empty() && (num[0] == '-' || num[0] == '+')) ? num.substr(1) : num;
    if (!all_digits(num_digits) || !all_digits(den))
      throw InputError(where, "'" + text + "' is not a rational p/q");
    mpz_class d(den, 10);
    if (d == 0) throw InputError(where, "'" + text + "' has a zero denominator");
    Rational q(mpz_class(num_digits, 10), d);
    q.canonicalize();
    return (!num.empty() && num[0] == '-') ? Rational(-q) : q;
  }
  Rational value;
  if (!parse_decimal(text, value))
    throw InputError(where, "'" + text + "' is not a number (decimal or p/q)");
  return value;
}

Rational rational_from_json(const support::JsonField& field) {
  const auto& j = field.json();
  if (j.is_number_integer()) return Rational(mpz_class(j.dump(), 10));
  if (j.is_number()) return parse_rational(j.dump(), field.where());
  if (j.is_string()) return parse_rational(j.get<std::string>(), field.where());
  field.fail("expected a number or a rational string such as \"3/7\"");
}

Rational rational_from_double(double value) {
  ensure(std::isfinite(value), "rational_from_double: non-finite value");
  Rational q(value);  // exact: mpq_set_d
  return q;
}

double to_double(const Rational& value) { return value.get_d(); }

std::string to_string(const Rational& value) { return value.get_str(); }

}  // namespace footlab::geometry
