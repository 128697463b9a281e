#include "support/text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "support/error.hpp"

namespace footlab::support {

std::string format_measured(double value, int digits) {
  ensure(digits >= 1 && digits <= 17, "format_measured: digits out of [1, 17]");
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0) return "0";
  char buffer[64];
  // Round to the significant digits first, so that 9.996 is read as 10.0 and not as 9.996.
  std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value);
  const double rounded = std::strtod(buffer, nullptr);
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(rounded))));
  if (exponent >= digits - 1 && exponent < 15) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  } else if (exponent >= -3 && exponent < digits - 1) {
    std::snprintf(buffer, sizeof buffer, "%.*f", digits - 1 - exponent, rounded);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, rounded);
    // "4.20e-07" -> "4.20e-7": the exponent without its padding zeros.
    std::string text = buffer;
    const auto e = text.find('e');
    std::size_t first = e + 2;
    while (first + 1 < text.size() && text[first] == '0') ++first;
    return text.substr(0, e + 2) + text.substr(first);
  }
  return buffer;
}

}  // namespace footlab::support
