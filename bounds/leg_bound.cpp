#include "bounds/leg_bound.hpp"

#include <algorithm>
#include <cmath>

#include "support/error.hpp"

namespace footlab::bounds {

std::string to_string(Variant v) {
  switch (v) {
    case Variant::proof: return "proof";
    case Variant::printed: return "printed";
    case Variant::printed_spheres: return "printed-spheres";
  }
  return "proof";
}

Variant parse_variant(const std::string& text, const std::string& where) {
  for (Variant v : {Variant::proof, Variant::printed, Variant::printed_spheres})
    if (text == to_string(v)) return v;
  throw InputError(where, "unknown variant '" + text + "' (expected proof, printed or printed-spheres)");
}

LegBound leg_bound(const LegBoundModel& model, double dL, double dtheta) {
  LegBound b;
  b.angles = angle_bounds(model.constants, dL, dtheta);
  if (!b.angles.valid) {
    b.valid = false;
    b.failed = b.angles.failed;
    return b;
  }
  const Parameters& p = model.constants.p;
  const AngleBounds& a = b.angles;
  const double t = std::fabs(dtheta);
  const double knee = model.constants.knee_axis_distance;  // l cos(lambda_min/2)
  auto add = [&](const char* name, const char* equation, double value) {
    b.terms[static_cast<size_t>(b.term_count++)] = LegBoundTerm{name, equation, value};
  };

  if (model.variant == Variant::printed) {
    // Theorem 4.3.1 as printed.
    const double r = std::max(p.r_T, p.r_C);
    add("expression 1 (knee spheres, as printed)", "Thm 4.3.1 (1)",
        a.alpha1 * (p.l + r) + 0.5 * a.alpha2 * (p.l + r) + a.delta_theta * (knee + r));
    add("expression 2 (calf sphere at the ankle, as printed)", "Thm 4.3.1 (2)",
        dL + a.alpha1 * p.r_C + a.alpha2 * p.r_C + a.beta * p.r_T + a.delta_theta * p.r_C);
    add("expression 3 (foot sphere, as printed)", "Thm 4.3.1 (3)", dL + 2 * std::sin(t / 2) * p.r_F);
  } else {
    const bool literal = model.variant == Variant::printed_spheres;
    const double rotations = a.alpha1 + a.alpha2 + a.beta;  // phases 1 and 2, axes through the hip
    add("thigh sphere at the hip", "(4.50)", (rotations + a.delta_theta) * p.r_T);
    add("thigh sphere at the knee", "(4.51)", rotations * (p.l + p.r_T) + a.delta_theta * (knee + p.r_T));
    add("calf sphere at the knee", "(4.52)", rotations * (p.l + p.r_C) + a.delta_theta * (knee + p.r_C));
    add("calf sphere at the ankle", "(4.53)",
        dL + (a.alpha1 + a.alpha2 + a.delta_theta) * p.r_C + a.beta * (literal ? p.r_T : p.r_C));
    add("foot sphere", "(4.54)", dL + 2 * std::sin(literal ? t : t / 2) * p.r_F);
  }
  for (int i = 0; i < b.term_count; ++i)
    if (b.largest < 0 || b.terms[static_cast<size_t>(i)].value > b.terms[static_cast<size_t>(b.largest)].value) b.largest = i;
  b.bound = b.terms[static_cast<size_t>(b.largest)].value;
  return b;
}

}  // namespace footlab::bounds
