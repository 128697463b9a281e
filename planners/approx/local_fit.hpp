#pragma once
// Local approximation by the quadratic program (3.7): least squares over the basis, subject to
// the sign of every sample. The strict inequalities are made solvable by a margin eps scaled to
// the data (docs/approx.md): g(s_i) >= eps where C(s_i) > 0 and g(s_i) <= -eps where
// C(s_i) <= 0, with eps = margin_factor * max_i |C(s_i)|. Since the constraints are
// homogeneous in the coefficients, the margin version is feasible exactly when (3.7) is.
#include <optional>
#include <vector>

#include "planners/approx/basis.hpp"
#include "planners/approx/box.hpp"
#include "planners/approx/leaf_function.hpp"
#include "planners/approx/qp.hpp"

namespace footlab::planners::approx {

// The QP of (3.7) for the samples (points: m per sample) in `box`, in the box's local frame.
QpProblem local_fit_problem(const Basis& basis, const Box& box, const std::vector<const double*>& points,
                            const std::vector<double>& values, double margin_factor);

// The fit, or nothing when the QP is infeasible or its solution fails the sign check on a
// sample (then the box is split: line 16 of Algorithm 1).
std::optional<LeafFunction> fit_local(const Basis& basis, const Box& box,
                                      const std::vector<const double*>& points,
                                      const std::vector<double>& values, double margin_factor);

// The fit of C = min_k c_k, component by component (T = components.size() / points.size(),
// components[i * T + k] = c_k(s_i), values[i] = C(s_i)): block k is the QP (3.7) of c_k with
// the constraints that make the minimum have C's sign on every sample: g_k(s_i) >= eps_k for
// every k where C(s_i) > 0, and g_k(s_i) <= -eps_k only for the k that is the minimum at s_i
// (the first one on ties) where C(s_i) <= 0; eps_k = margin_factor * max_i |c_k(s_i)|. The T
// problems are independent. Nothing when one is infeasible or the minimum fails the sign check.
// drop_positive: then LeafFunction::drop_positive_blocks (the blocks that cannot be a negative
// minimum anywhere in the box are removed), the sign check made after it.
std::optional<LeafFunction> fit_local_components(const Basis& basis, const Box& box,
                                                 const std::vector<const double*>& points,
                                                 const std::vector<double>& components,
                                                 const std::vector<double>& values, double margin_factor,
                                                 bool drop_positive = false);

// True when f has the sign of C on every sample: f > 0 where C > 0, f < 0 where C <= 0.
bool signs_correct(const Basis& basis, const LeafFunction& f, const std::vector<const double*>& points,
                   const std::vector<double>& values);

}  // namespace footlab::planners::approx
