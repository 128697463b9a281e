#pragma once
// The figures of §3.4.2 and §3.5.2, drawn by footlab (the thesis's are missing).
#include <filesystem>
#include <vector>

#include "planners/approx/compiled.hpp"
#include "planners/feasibility/isolated_step.hpp"
#include "planners/feasibility/region.hpp"
#include "support/json.hpp"

namespace footlab::planners::feasibility {

// Fig. 3.7: the region over the landing positions of the training samples that start in it
// (green feasible, red infeasible).
void draw_region(const approx::CompiledApproximation& approximation, const Region& region,
                 const std::filesystem::path& path);

// Fig. 3.6: the feasible landing region from a fixed start (x_i, y_i) on a grid of `cell`
// metres over the box, by the true f_sigma, for each orientation pair (theta_i, theta_f);
// the contours (cell edges between feasible and infeasible cells) in one colour per pair, and
// the areas and the symmetric differences from the pair (0, 0).
struct OrientationStudy {
  std::vector<std::pair<double, double>> pairs;  // degrees
  std::vector<double> area;                      // m^2 per pair
  std::vector<double> difference;                // m^2: symmetric difference from pairs[0]
  double area_of_box = 0;
  support::Json to_json() const;
};
OrientationStudy orientation_contours(const StepEvaluator& evaluator, Placement start, double cell, int jobs,
                                      const std::filesystem::path& path);

}  // namespace footlab::planners::feasibility
