#pragma once
// Small text helpers.
#include <cstddef>
#include <string>

namespace footlab::support {

// prefix followed by i ("q" and 3 -> "q3"); appended in place, which also keeps GCC 12 from its
// false -Wrestrict on `"q" + std::to_string(i)`.
inline std::string numbered(const char* prefix, std::size_t i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

// A measured quantity for a reader: rounded to `digits` significant figures (3 by default),
// never in exponent form between 10^-3 and 10^15, where integer digits are kept whole
// (0.002073468 -> "0.00207", 15.002455 -> "15.0", 2986.66 -> "2987", 4.2e-7 -> "4.20e-7").
// CSV files and claims.json keep full precision (format_number in support/csv.hpp).
std::string format_measured(double value, int digits = 3);

}  // namespace footlab::support
