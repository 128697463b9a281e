#pragma once
// The 4-parameter space of §3.4.2: the swing foot's initial and final positions (x_i, y_i,
// x_f, y_f) in the stable foot's frame, orientations 0. The box: x in [-0.25, 0.25] m (the
// issue's minimum), y in [0.16, 0.29] m (the thesis's bounds on the lateral distance, §3.4.2).
#include <cmath>

#include "planners/approx/box.hpp"
#include "planners/feasibility/isolated_step.hpp"

namespace footlab::planners::feasibility {

inline constexpr double kXMin = -0.25, kXMax = 0.25, kYMin = 0.16, kYMax = 0.29;
approx::Box parameter_box();  // (x_i, y_i, x_f, y_f)

inline StepGeometry step_of(const double* p) { return {{p[0], p[1], 0}, {p[2], p[3], 0}}; }

// C of Algorithm 1 for the step feasibility: sign(f_sigma) as +1 / -1 (f_sigma <= 0, or -inf
// where the IK fails, is -1): finite everywhere, as Algorithm 1 requires.
inline double sign_of(double f_sigma) { return f_sigma > 0 ? 1.0 : -1.0; }

}  // namespace footlab::planners::feasibility
