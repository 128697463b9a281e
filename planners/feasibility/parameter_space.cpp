#include "planners/feasibility/parameter_space.hpp"

#include <algorithm>

#include "support/error.hpp"

namespace footlab::planners::feasibility {

approx::Box parameter_box() { return {{kXMin, kYMin, kXMin, kYMin}, {kXMax, kYMax, kXMax, kYMax}}; }

std::string to_string(BuildTarget t) {
  switch (t) {
    case BuildTarget::margin: return "margin";
    case BuildTarget::sign: return "sign";
    case BuildTarget::terms: return "terms";
  }
  return "?";
}

std::string function_name(BuildTarget t) {
  switch (t) {
    case BuildTarget::sign: return "sign(f_sigma)";
    case BuildTarget::margin: return "max(min_k(term_k / sigma_k), -1) of f_sigma";
    case BuildTarget::terms: return "min_k of term_k / sigma_k clamped to [-1, 1], fitted term by term, of f_sigma";
  }
  return "?";
}

BuildTarget parse_target(const std::string& text, const std::string& where) {
  if (text == "margin") return BuildTarget::margin;
  if (text == "sign") return BuildTarget::sign;
  if (text == "terms") return BuildTarget::terms;
  throw InputError(where, "unknown target '" + text + "' (expected margin, terms or sign)");
}

void target_components(const wpg::Feasibility& f, const wpg::Margins& m, double* out) {
  const double terms[kTermCount] = {f.sc_term / m.sc, f.jl_term / m.jl, f.zd_term / m.zd, f.vz_term / m.vz};
  for (std::size_t k = 0; k < kTermCount; ++k) out[k] = f.reachable ? std::clamp(terms[k], -1.0, 1.0) : -1.0;
}

double target_value(BuildTarget t, const wpg::Feasibility& f, const wpg::Margins& m) {
  if (t == BuildTarget::terms) {
    double c[kTermCount];
    target_components(f, m, c);
    return *std::min_element(c, c + kTermCount);
  }
  if (t == BuildTarget::sign || !f.reachable) return sign_of(f.f_sigma);
  const double v = std::min({f.sc_term / m.sc, f.jl_term / m.jl, f.zd_term / m.zd, f.vz_term / m.vz});
  return v > -1 ? v : -1.0;
}

}  // namespace footlab::planners::feasibility
