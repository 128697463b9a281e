#include "planners/approx/box.hpp"

#include <cmath>

#include "support/csv.hpp"
#include "support/error.hpp"

namespace footlab::planners::approx {

double Box::volume() const {
  double v = 1;
  for (std::size_t i = 0; i < lo.size(); ++i) v *= hi[i] - lo[i];
  return v;
}

bool Box::contains(const double* x) const {
  for (std::size_t i = 0; i < lo.size(); ++i)
    if (x[i] < lo[i] || x[i] > hi[i]) return false;
  return true;
}

Box Box::left_half(std::size_t dim) const {
  Box b = *this;
  b.hi[dim] = centre(dim);
  return b;
}

Box Box::right_half(std::size_t dim) const {
  Box b = *this;
  b.lo[dim] = centre(dim);
  return b;
}

Box parse_box(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(',', start);
    const std::string part = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(v))
      throw InputError(flag, "'" + part + "' is not a finite number");
    values.push_back(v);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (values.size() % 2 != 0 || values.empty())
    throw InputError(flag, "expected a1,b1,...,am,bm (an even number of bounds), got " +
                               std::to_string(values.size()) + " numbers");
  Box box;
  for (std::size_t i = 0; i < values.size(); i += 2) {
    if (!(values[i] < values[i + 1]))
      throw InputError(flag, "dimension " + std::to_string(i / 2 + 1) + ": lower bound " +
                                 support::format_number(values[i]) + " is not below upper bound " +
                                 support::format_number(values[i + 1]));
    box.lo.push_back(values[i]);
    box.hi.push_back(values[i + 1]);
  }
  return box;
}

std::string format_box(const Box& box) {
  std::string s;
  for (std::size_t i = 0; i < box.dimension(); ++i) {
    if (i) s += ",";
    s += support::format_number(box.lo[i]) + "," + support::format_number(box.hi[i]);
  }
  return s;
}

}  // namespace footlab::planners::approx
