#include "planners/approx/leaf_function.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace footlab::planners::approx {

LeafFunction LeafFunction::frame_of(const Box& box, const Basis& basis, std::size_t components) {
  LeafFunction f;
  const std::size_t m = box.dimension();
  f.centre.resize(m);
  f.inv_half.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    f.centre[i] = box.centre(i);
    f.inv_half[i] = 2.0 / box.width(i);
  }
  f.coefficients.assign(basis.size() * components, 0.0);
  return f;
}

LeafFunction LeafFunction::constant(const Box& frame, const Basis& basis, double value, std::size_t components) {
  LeafFunction f = frame_of(frame, basis, components);
  for (std::size_t t = 0; t < components; ++t) f.coefficients[t * basis.size() + basis.constant_index()] = value;
  return f;
}

bool LeafFunction::is_constant(const Basis& basis) const {
  for (std::size_t k = 0; k < coefficients.size(); ++k)
    if (k % basis.size() != basis.constant_index() && coefficients[k] != 0) return false;
  return true;
}

void affine_global_coefficients(const LeafFunction& leaf, std::size_t m, double* out, std::size_t block) {
  const double* a = &leaf.coefficients[block * (m + 1)];
  double constant = a[0];
  for (std::size_t j = 0; j < m; ++j) {
    out[j] = a[j + 1] * leaf.inv_half[j];
    constant -= out[j] * leaf.centre[j];
  }
  out[m] = constant;
}

double LeafFunction::lower_bound(const Basis& basis, std::size_t block) const {
  const std::size_t K = basis.size();
  double bound = 0;
  for (std::size_t k = 0; k < K; ++k) {
    const double c = coefficients[block * K + k];
    bool constant = true, even = true;
    for (std::uint8_t e : basis.exponents()[k]) constant = constant && e == 0, even = even && e % 2 == 0;
    bound += constant ? c : even ? std::min(0.0, c) : -std::abs(c);
  }
  return bound;
}

void LeafFunction::drop_positive_blocks(const Basis& basis) {
  const std::size_t K = basis.size(), T = components(basis);
  std::vector<double> kept;
  std::size_t lowest = 0;
  double lowest_bound = 0;
  for (std::size_t t = 0; t < T; ++t) {
    double size = 0;
    for (std::size_t k = 0; k < K; ++k) size += std::abs(coefficients[t * K + k]);
    const double bound = lower_bound(basis, t);
    if (t == 0 || bound < lowest_bound) lowest = t, lowest_bound = bound;
    if (!(bound > 1e-9 * size)) kept.insert(kept.end(), &coefficients[t * K], &coefficients[t * K] + K);
  }
  if (kept.empty()) kept.assign(&coefficients[lowest * K], &coefficients[lowest * K] + K);
  coefficients = std::move(kept);
}

double LeafFunction::evaluate(const Basis& basis, const double* x) const {
  const std::size_t m = basis.dimension();
  const std::size_t T = components(basis), K = basis.size();
  if (basis.is_affine()) {
    double c[64];
    double v = 0;
    for (std::size_t t = 0; t < T; ++t) {
      affine_global_coefficients(*this, m, c, t);
      const double g = affine_value(c, x, m);
      v = t == 0 ? g : std::min(v, g);
    }
    return v;
  }
  std::vector<double> u(m), phi(K);
  for (std::size_t i = 0; i < m; ++i) u[i] = (x[i] - centre[i]) * inv_half[i];
  basis.evaluate(u.data(), phi.data());
  return min_of_fits(coefficients.data(), phi.data(), K, T);
}

}  // namespace footlab::planners::approx
