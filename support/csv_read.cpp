#include "support/csv_read.hpp"

#include <charconv>
#include <cmath>

#include "support/error.hpp"

namespace footlab::support {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == ',') cells.emplace_back();
    else if (c != '\r') cells.back() += c;
  }
  return cells;
}

double parse_csv_number(const std::string& cell, const std::string& where) {
  double v = 0;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) throw InputError(where, "expected a number, got \"" + cell + "\"");
  return v;
}

}  // namespace footlab::support
