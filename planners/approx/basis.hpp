#pragma once
// The finite-dimensional function space of the local fits (§3.3.4): monomials of the box's
// local coordinates u = (x - centre) / half-width in [-1, 1]^m. It must contain the
// constants; the affine space of (3.6) is the default, quadratics the common alternative.
#include <cstdint>
#include <string>
#include <vector>

namespace footlab::planners::approx {

class Basis {
 public:
  // exponents[k][i]: power of u_i in monomial k. InputError unless one monomial is constant.
  Basis(std::size_t dimension, std::vector<std::vector<std::uint8_t>> exponents);
  static Basis affine(std::size_t dimension);     // 1, u_1, ..., u_m: eq. (3.6)
  static Basis quadratic(std::size_t dimension);  // affine plus u_i u_j, i <= j
  static Basis named(const std::string& name, std::size_t dimension, const std::string& where);

  std::size_t dimension() const { return dimension_; }
  std::size_t size() const { return exponents_.size(); }
  const std::vector<std::vector<std::uint8_t>>& exponents() const { return exponents_; }
  std::size_t constant_index() const { return constant_; }
  // True for exactly {1, u_1, ..., u_m} in this order: fits then compile to global affine leaves.
  bool is_affine() const;
  std::string name() const;  // "affine", "quadratic" or "custom"

  // out[k] = monomial k at the local coordinates u (out has size()).
  void evaluate(const double* u, double* out) const;

 private:
  std::size_t dimension_;
  std::vector<std::vector<std::uint8_t>> exponents_;
  std::size_t constant_ = 0;
};

}  // namespace footlab::planners::approx
