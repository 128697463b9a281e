#include "bounds/bound_json.hpp"

#include <cmath>

#include "support/error.hpp"
#include "support/csv.hpp"

namespace footlab::bounds {

namespace {

using support::Json;

Json angles_json(const AngleBounds& a, const Parameters& p) {
  return {{"alpha_max", a.alpha_max()},
          {"alpha1_chord_4_46", a.alpha1},
          {"alpha2_chord_4_47", a.alpha2},
          {"beta_max", a.beta_max(p.lambda_max)},
          {"beta_chord_4_48", a.beta},
          {"delta_theta_chord_4_49", a.delta_theta}};
}

// The model the answer was computed with, echoed into every JSON answer.
void add_model(Json& j, Variant v, const Parameters& p) {
  j["variant"] = to_string(v);
  j["parameters"] = p.to_json();
}

}  // namespace

void require_finite(double v, const std::string& flag, bool non_negative) {
  if (!std::isfinite(v)) throw InputError(flag, "must be a finite number");
  if (non_negative && v < 0) throw InputError(flag, "must not be negative (a norm), got " + support::format_number(v));
}

Json leg_bound_json(const LegBound& b, const Parameters& p) {
  Json j;
  j["valid"] = b.valid;
  if (!b.valid) {
    j["bound"] = nullptr;
    j["failed_assumption"] = to_string(b.failed);
    j["assumption"] = describe(b.failed);
    return j;
  }
  j["bound"] = b.bound;
  Json terms = Json::array();
  for (int i = 0; i < b.term_count; ++i) {
    const auto& t = b.terms[static_cast<size_t>(i)];
    terms.push_back({{"name", t.name}, {"equation", t.equation}, {"value", t.value}});
  }
  j["terms"] = terms;
  j["largest_term"] = b.terms[static_cast<size_t>(b.largest)].equation;
  j["angle_bounds"] = angles_json(b.angles, p);
  return j;
}

Json leg_answer_json(const LegBound& b, const Parameters& p, Variant v, double dL, double dtheta) {
  Json j = leg_bound_json(b, p);
  j["dL"] = dL;
  j["dtheta"] = dtheta;
  add_model(j, v, p);
  return j;
}

Json hausdorff_answer_json(const HausdorffBound& h, const Parameters& p, Variant v, double dx, double dy,
                           double dtheta) {
  Json j;
  j["bound"] = h.valid() ? Json(h.bound) : Json(nullptr);
  j["valid"] = h.valid();
  j["com_shift"] = h.com_shift;
  j["omega"] = h.omega;
  j["leg_dL"] = h.leg_dL;
  j["leg_dtheta"] = h.leg_dtheta;
  j["leg"] = leg_bound_json(h.leg, p);
  j["dx"] = dx;
  j["dy"] = dy;
  j["dtheta"] = dtheta;
  add_model(j, v, p);
  return j;
}

}  // namespace footlab::bounds
