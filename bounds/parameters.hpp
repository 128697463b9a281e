#pragma once
// The geometric parameters of the sensitivity bounds of §4.3 (Theorems 4.3.1 and 4.3.2), with
// the "standard values" of §4.3.5 as defaults.
#include <string>
#include <vector>

#include "support/json.hpp"

namespace footlab::bounds {

inline constexpr double kPi = 3.14159265358979323846;

struct Parameters {
  double r_T = 0.15;         // radius of the thigh's spheres and cylinder (m)
  double r_C = 0.15;         // radius of the calf's spheres and cylinder (m)
  double r_F = 0.20;         // radius of the foot's sphere, centred at the ankle (m)
  double l = 0.30;           // length of the thigh and of the calf (m)
  double r_max = 0.50;       // radius of a vertical cylinder about the CoM holding the lower body (m)
  double lambda_min = kPi / 3;  // knee angle range, 0 < lambda_min <= lambda_max < pi (rad)
  // §4.3.5 prints lambda_max = pi/3 = lambda_min, surely a typo (the knee could not move, and the
  // leg length would be fixed). We keep the printed value as the default so that every deviation
  // from the printed text is explicit; docs/bounds.md and the claim table-4.1 discuss readings.
  double lambda_max = kPi / 3;
  double gamma_max = kPi / 4;  // largest angle between the vertical and the hip-ankle vector, < pi/3

  // Throws InputError(where, ...) unless every restriction of §4.3.3 holds: lengths > 0,
  // 0 < lambda_min <= lambda_max < pi, 0 <= gamma_max < pi/3.
  void validate(const std::string& where) const;

  support::Json to_json() const;
};

// The names accepted by set_parameter, in declaration order.
const std::vector<std::string>& parameter_names();

// Sets one parameter by name; InputError(where) for an unknown name. Does not validate ranges.
void set_parameter(Parameters& p, const std::string& name, double value, const std::string& where);

// Applies overrides "name=value" (each an element of `overrides`), then validates. InputError
// naming `where` (e.g. "--param") for an unknown name, a malformed number or a value out of range.
Parameters parse_parameters(const std::vector<std::string>& overrides, const std::string& where,
                            Parameters base = {});

}  // namespace footlab::bounds
