#include "support/bigint.hpp"

#include "support/error.hpp"

namespace footlab::support {

std::optional<BigInt> parse_bigint(const std::string& text) {
  size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  if (i == text.size()) return std::nullopt;
  for (size_t j = i; j < text.size(); ++j)
    if (text[j] < '0' || text[j] > '9') return std::nullopt;
  return BigInt(text[0] == '+' ? text.substr(1) : text, 10);
}

bool fits_int64(const BigInt& v) {
  static const BigInt lo = from_int64(INT64_MIN), hi = from_int64(INT64_MAX);
  return v >= lo && v <= hi;
}

std::int64_t to_int64(const BigInt& v) {
  ensure(fits_int64(v), "to_int64: value does not fit in 64 bits");
  // mpz_get_si is exact on 64-bit longs, which Debian's amd64 and arm64 have.
  static_assert(sizeof(long) == 8, "footlab assumes 64-bit long");
  return mpz_get_si(v.get_mpz_t());
}

BigInt from_int64(std::int64_t v) {
  static_assert(sizeof(long) == 8, "footlab assumes 64-bit long");
  return BigInt(static_cast<long>(v));
}

std::string to_string(const BigInt& v) { return v.get_str(10); }

}  // namespace footlab::support
