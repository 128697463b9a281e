#pragma once
// The restriction f|B of the approximation to one leaf-box: a combination of the basis
// monomials in the local coordinates u = (x - centre) * inv_half of the box it was fitted on.
// An empty box created by a split keeps its parent's function ("we don't modify f|B",
// §3.3.4), hence the frame is stored with the coefficients.
//
// When C is the minimum of T components (Approximator::set_component_function), a leaf holds T
// blocks of coefficients, one fit per component, and its value is their minimum: the kinks of
// the min are then exact instead of smoothed by one affine fit. T = 1 is the thesis's case.
#include <algorithm>
#include <vector>

#include "planners/approx/basis.hpp"
#include "planners/approx/box.hpp"

namespace footlab::planners::approx {

struct LeafFunction {
  std::vector<double> centre, inv_half, coefficients;  // coefficients: T blocks of basis.size()

  // Every block the constant `value` (so the minimum is `value`).
  static LeafFunction constant(const Box& frame, const Basis& basis, double value, std::size_t components = 1);
  static LeafFunction frame_of(const Box& box, const Basis& basis, std::size_t components = 1);  // zeros
  std::size_t components(const Basis& basis) const { return coefficients.size() / basis.size(); }
  bool is_constant(const Basis& basis) const;
  // f|B(x): the minimum over the blocks. For the affine basis this is exactly (bit for bit)
  // what the compiled evaluator computes, so sign checks made while building hold for the
  // compiled approximation.
  double evaluate(const Basis& basis, const double* x) const;
  // A lower bound of block `block` on the frame's box (u in [-1, 1]^m): the constant, minus |c|
  // for a monomial with an odd power, plus min(0, c) for one of even powers only.
  double lower_bound(const Basis& basis, std::size_t block) const;
  // Removes the blocks that are positive on the whole box (lower bound above a relative slack
  // for rounding), keeping at least one (the one of the lowest bound). The value changes, but
  // not its sign anywhere in the box: a positive block is the minimum only where every block is
  // positive. Fewer blocks to evaluate (version 3 of the file stores their count per leaf).
  void drop_positive_blocks(const Basis& basis);
};

// Block `block` of an affine leaf in global coordinates: out[j] (j < m) multiplies x_j, out[m]
// is the constant.
void affine_global_coefficients(const LeafFunction& leaf, std::size_t m, double* out, std::size_t block = 0);
inline double affine_value(const double* c, const double* x, std::size_t m) {
  double v = c[m];
  for (std::size_t j = 0; j < m; ++j) v += c[j] * x[j];
  return v;
}
// One fit's value coefficients · φ, summed in four interleaved partial sums (monomial k into sum
// k mod 4, then (s0 + s1) + (s2 + s3)): four short chains of additions instead of one long one,
// so that a query does not wait on K dependent additions. K a template parameter or not, the
// same operations in the same order, hence the same bits.
template <std::size_t K>
inline double fit_value(const double* c, const double* phi) {
  double s[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < K; ++k) s[k % 4] += c[k] * phi[k];
  return (s[0] + s[1]) + (s[2] + s[3]);
}
inline double fit_value(const double* c, const double* phi, std::size_t K) {
  double s[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < K; ++k) s[k % 4] += c[k] * phi[k];
  return (s[0] + s[1]) + (s[2] + s[3]);
}
// min over a leaf's T fits of coefficients[t·K ..] · φ (the value of a non-affine leaf, φ its
// basis functions at the point); the compiled evaluator uses it too, for the same bits.
inline double min_of_fits(const double* coefficients, const double* phi, std::size_t K, std::size_t T) {
  double v = fit_value(coefficients, phi, K);
  for (std::size_t t = 1; t < T; ++t) v = std::min(v, fit_value(coefficients + t * K, phi, K));
  return v;
}
template <std::size_t K>
inline double min_of_fits(const double* coefficients, const double* phi, std::size_t T) {
  double v = fit_value<K>(coefficients, phi);
  for (std::size_t t = 1; t < T; ++t) v = std::min(v, fit_value<K>(coefficients + t * K, phi));
  return v;
}

}  // namespace footlab::planners::approx
