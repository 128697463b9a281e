// The sweep experiment bounds.covering: one row of Table 4.1 under one reading
// (experiments/configs/bounds-table-readings.yaml sweeps it).
#include "bounds/claims.hpp"
#include "bounds/covering.hpp"
#include "support/error.hpp"

namespace footlab::bounds {

std::vector<support::Experiment> experiments() {
  support::Experiment covering;
  covering.name = "bounds.covering";
  covering.description =
      "Best regular grid covering of the input space of §4.3.5 for a number of points, under a reading of lambda_max, "
      "a covering convention and a variant of Theorem 4.3.1 (Table 4.1)";
  covering.defaults = {{"lambda_max", Parameters{}.lambda_max}, {"convention", "half"}, {"variant", "proof"},
                       {"points", 1000000}};
  covering.run = [](const support::JsonField& params, std::uint64_t) {
    Parameters p;
    p.lambda_max = params["lambda_max"].as_double();
    p.validate(params["lambda_max"].where());
    const Convention convention = parse_convention(params["convention"].as_string(), params["convention"].where());
    const Variant variant = parse_variant(params["variant"].as_string(), params["variant"].where());
    const std::int64_t points = params["points"].as_int64();
    if (points < 1) params["points"].fail("must be at least 1");
    const CoveringResult r = best_covering(CoveringProblem(p, variant, convention), points);
    return support::Json{{"valid", r.found},
                         {"margin_cm", r.found ? 100 * r.margin : -1.0},
                         {"nx", r.shape.nx},
                         {"ny", r.shape.ny},
                         {"ntheta", r.shape.ntheta},
                         {"grid_points", r.shape.points()},
                         {"shapes_evaluated", r.shapes_evaluated}};
  };
  return {covering};
}

}  // namespace footlab::bounds
