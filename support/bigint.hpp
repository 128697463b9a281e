#pragma once
// Arbitrary-precision integers (GMP) for counters and exact arithmetic.
#include <cstdint>
#include <optional>
#include <string>

#include <gmpxx.h>

namespace footlab::support {

using BigInt = mpz_class;

// Parses an optional sign and decimal digits, nothing else; nullopt otherwise.
std::optional<BigInt> parse_bigint(const std::string& text);

bool fits_int64(const BigInt& v);
std::int64_t to_int64(const BigInt& v);  // precondition: fits_int64(v)
BigInt from_int64(std::int64_t v);
std::string to_string(const BigInt& v);

}  // namespace footlab::support
