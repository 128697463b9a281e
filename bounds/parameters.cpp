#include "bounds/parameters.hpp"

#include <charconv>
#include <cmath>

#include "support/csv.hpp"
#include "support/error.hpp"

namespace footlab::bounds {

namespace {

struct Field {
  const char* name;
  double Parameters::*member;
};

constexpr Field kFields[] = {
    {"r_T", &Parameters::r_T},           {"r_C", &Parameters::r_C},
    {"r_F", &Parameters::r_F},           {"l", &Parameters::l},
    {"r_max", &Parameters::r_max},       {"lambda_min", &Parameters::lambda_min},
    {"lambda_max", &Parameters::lambda_max}, {"gamma_max", &Parameters::gamma_max},
};

std::string known_names() {
  std::string s;
  for (const auto& f : kFields) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

double parse_double(const std::string& text, const std::string& where, const std::string& name) {
  double v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || p != end || !std::isfinite(v))
    throw InputError(where, "value of " + name + " '" + text + "' is not a finite number");
  return v;
}

}  // namespace

const std::vector<std::string>& parameter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& f : kFields) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

void set_parameter(Parameters& p, const std::string& name, double value, const std::string& where) {
  for (const auto& f : kFields) {
    if (name == f.name) {
      p.*(f.member) = value;
      return;
    }
  }
  throw InputError(where, "unknown parameter '" + name + "' (known: " + known_names() + ")");
}

void Parameters::validate(const std::string& where) const {
  auto positive = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0))
      throw InputError(where, std::string(name) + " = " + support::format_number(v) + " must be a positive length (m)");
  };
  positive(r_T, "r_T");
  positive(r_C, "r_C");
  positive(r_F, "r_F");
  positive(l, "l");
  positive(r_max, "r_max");
  // Restrictions of §4.3.3: 0 < lambda_min <= lambda_max < pi and 0 <= gamma <= gamma_max < pi/3.
  if (!(lambda_min > 0 && lambda_min < kPi))
    throw InputError(where, "lambda_min = " + support::format_number(lambda_min) + " must lie in (0, pi)");
  if (!(lambda_max > 0 && lambda_max < kPi))
    throw InputError(where, "lambda_max = " + support::format_number(lambda_max) + " must lie in (0, pi)");
  if (!(lambda_min <= lambda_max))
    throw InputError(where, "lambda_min = " + support::format_number(lambda_min) + " must not exceed lambda_max = " +
                                support::format_number(lambda_max));
  if (!(gamma_max >= 0 && gamma_max < kPi / 3))
    throw InputError(where, "gamma_max = " + support::format_number(gamma_max) + " must lie in [0, pi/3)");
}

support::Json Parameters::to_json() const {
  support::Json j = support::Json::object();
  for (const auto& f : kFields) j[f.name] = this->*(f.member);
  return j;
}

Parameters parse_parameters(const std::vector<std::string>& overrides, const std::string& where, Parameters base) {
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(where, "'" + item + "' is not of the form name=value (names: " + known_names() + ")");
    const std::string name = item.substr(0, eq);
    Parameters probe = base;  // an unknown name is reported before a malformed value
    set_parameter(probe, name, 0.0, where);
    set_parameter(base, name, parse_double(item.substr(eq + 1), where, name), where);
  }
  base.validate(where);
  return base;
}

}  // namespace footlab::bounds
