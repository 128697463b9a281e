#pragma once
// Theorem 4.3.1 (§4.3.3): a bound B(||dL||, |dtheta|) on the displacement of any point of the
// 6-DOF leg when its configuration (L, theta) changes to (L + dL, theta + dtheta).
#include <array>
#include <string>

#include "bounds/angle_bounds.hpp"

namespace footlab::bounds {

enum class Variant {
  // The maximum of the per-sphere bounds (4.50)-(4.54) as the proof derives them, with two
  // corrections the proof's own text supports: the beta term of (4.53) uses r_C ("the distance
  // of the points of the sphere to the rotation axis is at most r_C"), and (4.54) uses
  // 2 sin(|dtheta|/2) r_F (a rotation by dtheta about the sphere's centre).
  proof,
  // The three expressions printed in the statement of Theorem 4.3.1: expression 1 lacks the
  // beta term of (4.51) and the factor 2 of its alpha_2 term; expression 2 is (4.53) with r_T in
  // its beta term; expression 3 is ||dL|| + 2 sin(|dtheta|/2) r_F.
  printed,
  // The per-sphere bounds (4.50)-(4.54) exactly as printed in the proof: (4.53) with r_T in its
  // beta term and (4.54) with 2 sin(|dtheta|) r_F.
  printed_spheres,
};

std::string to_string(Variant v);
Variant parse_variant(const std::string& text, const std::string& where);  // InputError if unknown

struct LegBoundTerm {
  const char* name = "";      // "thigh sphere at the hip"
  const char* equation = "";  // "(4.50)"
  double value = 0;           // metres
};

struct LegBound {
  double bound = 0;  // metres: the maximum of the terms (meaningless unless valid)
  std::array<LegBoundTerm, 5> terms{};
  int term_count = 0;
  int largest = -1;  // index of the largest term
  AngleBounds angles;
  bool valid = true;
  Assumption failed = Assumption::none;
};

// Parameters with their derived constants, built once per parameter set.
struct LegBoundModel {
  LegBoundModel(const Parameters& p, Variant v) : constants(p), variant(v) {}
  AngleBoundConstants constants;
  Variant variant;
};

LegBound leg_bound(const LegBoundModel& model, double dL, double dtheta);
inline LegBound leg_bound(const Parameters& p, Variant v, double dL, double dtheta) {
  return leg_bound(LegBoundModel(p, v), dL, dtheta);
}

}  // namespace footlab::bounds
