#pragma once
// The 4-parameter space of §3.4.2: the swing foot's initial and final positions (x_i, y_i,
// x_f, y_f) in the stable foot's frame, orientations 0. The box: x in [-0.25, 0.25] m (our
// minimum), y in [0.16, 0.29] m (the thesis's bounds on the lateral distance, §3.4.2).
#include <cmath>
#include <string>

#include "planners/approx/box.hpp"
#include "planners/feasibility/isolated_step.hpp"

namespace footlab::planners::feasibility {

inline constexpr double kXMin = -0.25, kXMax = 0.25, kYMin = 0.16, kYMax = 0.29;
approx::Box parameter_box();  // (x_i, y_i, x_f, y_f)

inline StepGeometry step_of(const double* p) { return {{p[0], p[1], 0}, {p[2], p[3], 0}}; }

// The truth of a step, and C of Algorithm 1 for BuildTarget::sign: sign(f_sigma) as +1 / -1
// (f_sigma <= 0, or -inf where the IK fails, is -1): finite everywhere, as Algorithm 1 requires.
inline double sign_of(double f_sigma) { return f_sigma > 0 ? 1.0 : -1.0; }

// What Algorithm 1 learns (§3.3.4 fits C itself, not its sign: the swept-volume field of §3.3
// is a distance). `sign`: sign_of(f_sigma), the thesis's form for the step feasibility (§3.5.1).
// `margin` (the default): f_sigma's four terms of (3.3) each in units of its own margin,
//   C = max(min(SC_term / sigma_SC, JL_term / sigma_JL, ZD_term / sigma_ZD, VZ_term / sigma_VZ), -1),
// -1 where the IK fails. Each term of (3.3) is a quantity minus or plus its margin, in metres,
// radians or m^2; divided by its margin it reads "how many margins from the limit", and the
// minimum has f_sigma's sign since every margin is positive. It is at most 1 by definition
// (sigma_ZD - max ZD <= sigma_ZD, sigma_VZ - mean ZD^2 <= sigma_VZ); the clamp at -1 (one
// margin beyond the limit) makes the negative side as wide, so C lies in [-1, 1]. With C
// continuous, the affine fit of a frontier leaf follows its slope and puts the zero where C
// crosses it, instead of fitting a step; and co(B) (3.4) favours the leaves where |C| is small.
// `terms`: the same C, learnt term by term (Approximator::set_component_function): the four
//   components c_k = term_k / sigma_k clamped to [-1, 1] (all -1 where the IK fails) are fitted
//   separately in each mixed leaf and a query answers their minimum, so the kinks of the min
//   (where the active term of (3.3) changes) are exact instead of smoothed by one affine fit.
//   min_k c_k is the margin's C (the clamp at 1 changes nothing: the ZD component is <= 1).
enum class BuildTarget { margin, sign, terms };
inline constexpr std::size_t kTermCount = 4;  // SC, JL, ZD, VZ of (3.3)
std::string to_string(BuildTarget t);
// The function a build learns, as its journal and FEAS.bin's provenance name it.
std::string function_name(BuildTarget t);
BuildTarget parse_target(const std::string& text, const std::string& where);
// C for the target: positive iff f_sigma > 0, finite, in [-1, 1] (terms: min of the components).
double target_value(BuildTarget t, const wpg::Feasibility& f, const wpg::Margins& margins);
// The kTermCount components of BuildTarget::terms, in the order SC, JL, ZD, VZ.
void target_components(const wpg::Feasibility& f, const wpg::Margins& margins, double* out);

}  // namespace footlab::planners::feasibility
