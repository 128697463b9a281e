#pragma once
// The restriction f|B of the approximation to one leaf-box: a combination of the basis
// monomials in the local coordinates u = (x - centre) * inv_half of the box it was fitted on.
// An empty box created by a split keeps its parent's function ("we don't modify f|B",
// §3.3.4), hence the frame is stored with the coefficients.
#include <vector>

#include "planners/approx/basis.hpp"
#include "planners/approx/box.hpp"

namespace footlab::planners::approx {

struct LeafFunction {
  std::vector<double> centre, inv_half, coefficients;

  static LeafFunction constant(const Box& frame, const Basis& basis, double value);
  static LeafFunction frame_of(const Box& box, const Basis& basis);  // zero coefficients
  bool is_constant(const Basis& basis) const;
  // f|B(x). For the affine basis this is exactly (bit for bit) what the compiled evaluator
  // computes, so sign checks made while building hold for the compiled approximation.
  double evaluate(const Basis& basis, const double* x) const;
};

// Affine leaf in global coordinates: out[j] (j < m) multiplies x_j, out[m] is the constant.
void affine_global_coefficients(const LeafFunction& leaf, std::size_t m, double* out);
inline double affine_value(const double* c, const double* x, std::size_t m) {
  double v = c[m];
  for (std::size_t j = 0; j < m; ++j) v += c[j] * x[j];
  return v;
}

}  // namespace footlab::planners::approx
