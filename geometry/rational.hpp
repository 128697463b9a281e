#pragma once
// Exact rationals (GMP) for coordinates given as decimals ("0.125") or fractions ("3/7"),
// and exact conversion of doubles: every double is a rational, so a point computed in floating
// point can be checked exactly once it is fixed.
#include <string>

#include <gmpxx.h>

#include "support/json.hpp"

namespace footlab::geometry {

using Rational = mpq_class;

// "3/7", "-2", "0.125", "1e-3"; InputError naming `where` when malformed or a zero denominator.
Rational parse_rational(const std::string& text, const std::string& where);
// A JSON number or a string as above.
Rational rational_from_json(const support::JsonField& field);
// The exact value of a finite double.
Rational rational_from_double(double value);
double to_double(const Rational& value);
// Canonical text: "p/q" or "p".
std::string to_string(const Rational& value);

struct RationalPoint {
  Rational x, y;
};

}  // namespace footlab::geometry
