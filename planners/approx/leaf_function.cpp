#include "planners/approx/leaf_function.hpp"

namespace footlab::planners::approx {

LeafFunction LeafFunction::frame_of(const Box& box, const Basis& basis) {
  LeafFunction f;
  const std::size_t m = box.dimension();
  f.centre.resize(m);
  f.inv_half.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    f.centre[i] = box.centre(i);
    f.inv_half[i] = 2.0 / box.width(i);
  }
  f.coefficients.assign(basis.size(), 0.0);
  return f;
}

LeafFunction LeafFunction::constant(const Box& frame, const Basis& basis, double value) {
  LeafFunction f = frame_of(frame, basis);
  f.coefficients[basis.constant_index()] = value;
  return f;
}

bool LeafFunction::is_constant(const Basis& basis) const {
  for (std::size_t k = 0; k < coefficients.size(); ++k)
    if (k != basis.constant_index() && coefficients[k] != 0) return false;
  return true;
}

void affine_global_coefficients(const LeafFunction& leaf, std::size_t m, double* out) {
  double constant = leaf.coefficients[0];
  for (std::size_t j = 0; j < m; ++j) {
    out[j] = leaf.coefficients[j + 1] * leaf.inv_half[j];
    constant -= out[j] * leaf.centre[j];
  }
  out[m] = constant;
}

double LeafFunction::evaluate(const Basis& basis, const double* x) const {
  const std::size_t m = basis.dimension();
  if (basis.is_affine()) {
    double c[64];
    affine_global_coefficients(*this, m, c);
    return affine_value(c, x, m);
  }
  std::vector<double> u(m), phi(basis.size());
  for (std::size_t i = 0; i < m; ++i) u[i] = (x[i] - centre[i]) * inv_half[i];
  basis.evaluate(u.data(), phi.data());
  double v = 0;
  for (std::size_t k = 0; k < phi.size(); ++k) v += coefficients[k] * phi[k];
  return v;
}

}  // namespace footlab::planners::approx
