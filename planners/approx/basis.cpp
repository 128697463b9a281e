#include "planners/approx/basis.hpp"

#include "support/error.hpp"

namespace footlab::planners::approx {

Basis::Basis(std::size_t dimension, std::vector<std::vector<std::uint8_t>> exponents)
    : dimension_(dimension), exponents_(std::move(exponents)) {
  bool found = false;
  for (std::size_t k = 0; k < exponents_.size(); ++k) {
    if (exponents_[k].size() != dimension_)
      throw InputError("basis", "monomial " + std::to_string(k) + " has " +
                                    std::to_string(exponents_[k].size()) + " exponents, expected " +
                                    std::to_string(dimension_));
    bool constant = true;
    for (auto e : exponents_[k]) constant = constant && e == 0;
    if (constant && !found) {
      constant_ = k;
      found = true;
    }
  }
  if (!found) throw InputError("basis", "the function space must contain the constants (§3.3.4)");
}

Basis Basis::affine(std::size_t m) {
  std::vector<std::vector<std::uint8_t>> e(m + 1, std::vector<std::uint8_t>(m, 0));
  for (std::size_t i = 0; i < m; ++i) e[i + 1][i] = 1;
  return Basis(m, std::move(e));
}

Basis Basis::quadratic(std::size_t m) {
  std::vector<std::vector<std::uint8_t>> e = affine(m).exponents_;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i; j < m; ++j) {
      std::vector<std::uint8_t> row(m, 0);
      row[i] += 1;
      row[j] += 1;
      e.push_back(row);
    }
  return Basis(m, std::move(e));
}

Basis Basis::named(const std::string& name, std::size_t m, const std::string& where) {
  if (name == "affine") return affine(m);
  if (name == "quadratic") return quadratic(m);
  throw InputError(where, "unknown basis '" + name + "' (expected affine or quadratic)");
}

bool Basis::is_affine() const { return exponents_ == affine(dimension_).exponents_; }

std::string Basis::name() const {
  if (is_affine()) return "affine";
  if (exponents_ == quadratic(dimension_).exponents_) return "quadratic";
  return "custom";
}

void Basis::evaluate(const double* u, double* out) const {
  for (std::size_t k = 0; k < exponents_.size(); ++k) {
    double v = 1;
    for (std::size_t i = 0; i < dimension_; ++i)
      for (std::uint8_t p = 0; p < exponents_[k][i]; ++p) v *= u[i];
    out[k] = v;
  }
}

}  // namespace footlab::planners::approx
