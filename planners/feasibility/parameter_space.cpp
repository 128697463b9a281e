#include "planners/feasibility/parameter_space.hpp"

#include <algorithm>

#include "support/error.hpp"

namespace footlab::planners::feasibility {

approx::Box parameter_box() { return {{kXMin, kYMin, kXMin, kYMin}, {kXMax, kYMax, kXMax, kYMax}}; }

std::string to_string(BuildTarget t) {
  switch (t) {
    case BuildTarget::margin: return "margin";
    case BuildTarget::sign: return "sign";
  }
  return "?";
}

std::string function_name(BuildTarget t) {
  switch (t) {
    case BuildTarget::sign: return "sign(f_sigma)";
    case BuildTarget::margin: return "max(min_k(term_k / sigma_k), -1) of f_sigma";
  }
  return "?";
}

BuildTarget parse_target(const std::string& text, const std::string& where) {
  if (text == "margin") return BuildTarget::margin;
  if (text == "sign") return BuildTarget::sign;
  throw InputError(where, "unknown target '" + text + "' (expected margin or sign)");
}

double target_value(BuildTarget t, const wpg::Feasibility& f, const wpg::Margins& m) {
  if (t == BuildTarget::sign || !f.reachable) return sign_of(f.f_sigma);
  const double v = std::min({f.sc_term / m.sc, f.jl_term / m.jl, f.zd_term / m.zd, f.vz_term / m.vz});
  return v > -1 ? v : -1.0;
}

}  // namespace footlab::planners::feasibility
