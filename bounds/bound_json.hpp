#pragma once
// The JSON answers of `footlab bounds leg` and `footlab bounds hausdorff`, shared by the CLI and
// the Python module: Theorem 4.3.1's bound with its terms and angle bounds, Theorem 4.3.2's
// (eq. 4.55) with its parts, and the model (variant, §4.3.5 parameters) they were computed with.
#include <string>

#include "bounds/hausdorff_bound.hpp"
#include "support/json.hpp"

namespace footlab::bounds {

// The arguments' check of the CLI: a finite number, and not negative with `non_negative` (a
// norm); InputError naming `flag` otherwise.
void require_finite(double v, const std::string& flag, bool non_negative);

// {"valid", "bound" (null unless valid), "terms", "largest_term", "angle_bounds"} or, when an
// assumption fails, {"valid": false, "bound": null, "failed_assumption", "assumption"}.
support::Json leg_bound_json(const LegBound& bound, const Parameters& p);
// `footlab bounds leg --json`: leg_bound_json with dL, dtheta and the model.
support::Json leg_answer_json(const LegBound& bound, const Parameters& p, Variant v, double dL, double dtheta);
// `footlab bounds hausdorff --json`.
support::Json hausdorff_answer_json(const HausdorffBound& h, const Parameters& p, Variant v, double dx, double dy,
                                    double dtheta);

}  // namespace footlab::bounds
