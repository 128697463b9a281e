#pragma once
// An approximation that judges every step of the 4-parameter box feasible: Algorithms 1-2 on the
// constant +1, for tests of what a steering mechanism does with the approximation's false
// positives.
#include "planners/approx/approximator.hpp"
#include "planners/approx/compiled.hpp"
#include "planners/feasibility/parameter_space.hpp"

namespace footlab::planners::feasibility {

inline approx::CompiledApproximation permissive_approximation() {
  approx::Approximator a(parameter_box(), [](const double*) { return 1.0; }, approx::Basis::affine(4), approx::Parameters{});
  a.run_until(40);
  return approx::compile(a, approx::Provenance{"+1"});
}

}  // namespace footlab::planners::feasibility::testing
