#include "planners/approx/local_fit.hpp"

#include <algorithm>
#include <cmath>

namespace footlab::planners::approx {

namespace {

// min_i (g(s_i) - target_i)^2 subject to sign_i * g(s_i) >= eps for every i with sign_i != 0.
QpProblem constrained_fit(const Basis& basis, const Box& box, const std::vector<const double*>& points,
                          const std::vector<double>& targets, const std::vector<int>& signs, double eps) {
  const std::size_t m = basis.dimension(), K = basis.size(), l = points.size();
  const LeafFunction frame = LeafFunction::frame_of(box, basis);
  Eigen::MatrixXd Phi(static_cast<Eigen::Index>(l), static_cast<Eigen::Index>(K));
  std::vector<double> u(m), phi(K);
  for (std::size_t i = 0; i < l; ++i) {
    for (std::size_t d = 0; d < m; ++d) u[d] = (points[i][d] - frame.centre[d]) * frame.inv_half[d];
    basis.evaluate(u.data(), phi.data());
    for (std::size_t k = 0; k < K; ++k) Phi(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = phi[k];
  }
  const Eigen::Map<const Eigen::VectorXd> c(targets.data(), static_cast<Eigen::Index>(l));
  // sum_i (g(s_i) - C(s_i))^2 = w'(Phi'Phi)w - 2 (Phi'c)'w + |c|^2, i.e. 1/2 w'Gw + a'w with
  // G = 2 Phi'Phi, a = -2 Phi'c. With fewer samples than monomials Phi'Phi is singular; a ridge
  // of relative size 1e-9 makes G definite without moving the fit measurably.
  QpProblem qp;
  const Eigen::MatrixXd gram = Phi.transpose() * Phi;
  const double ridge = 1e-9 * (gram.trace() / static_cast<double>(K) + 1.0);
  qp.G = 2.0 * gram + 2.0 * ridge * Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(K), static_cast<Eigen::Index>(K));
  qp.a = -2.0 * Phi.transpose() * c;
  Eigen::Index constrained = 0;
  for (int sign : signs) constrained += sign != 0;
  qp.N.resize(static_cast<Eigen::Index>(K), constrained);
  qp.b = Eigen::VectorXd::Constant(constrained, eps);
  Eigen::Index column = 0;
  for (std::size_t i = 0; i < l; ++i)
    if (signs[i] != 0)
      qp.N.col(column++) = static_cast<double>(signs[i]) * Phi.row(static_cast<Eigen::Index>(i)).transpose();
  return qp;
}

double margin_of(const std::vector<double>& targets, double margin_factor) {
  double max_abs = 0;
  for (double v : targets) max_abs = std::max(max_abs, std::abs(v));
  return margin_factor * (max_abs > 0 ? max_abs : 1.0);
}

// The solution of the QP as block `block` of f; false when it has none.
bool solve_into(const QpProblem& problem, std::size_t block, LeafFunction& f) {
  const QpResult r = solve_qp(problem);
  if (r.status != QpResult::Status::optimal) return false;
  const std::size_t K = static_cast<std::size_t>(r.x.size());
  for (std::size_t k = 0; k < K; ++k) f.coefficients[block * K + k] = r.x(static_cast<Eigen::Index>(k));
  return true;
}

}  // namespace

QpProblem local_fit_problem(const Basis& basis, const Box& box, const std::vector<const double*>& points,
                            const std::vector<double>& values, double margin_factor) {
  std::vector<int> signs(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) signs[i] = values[i] > 0 ? 1 : -1;
  return constrained_fit(basis, box, points, values, signs, margin_of(values, margin_factor));
}

bool signs_correct(const Basis& basis, const LeafFunction& f, const std::vector<const double*>& points,
                   const std::vector<double>& values) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double g = f.evaluate(basis, points[i]);
    if (values[i] > 0 ? !(g > 0) : !(g < 0)) return false;
  }
  return true;
}

std::optional<LeafFunction> fit_local(const Basis& basis, const Box& box,
                                      const std::vector<const double*>& points,
                                      const std::vector<double>& values, double margin_factor) {
  LeafFunction f = LeafFunction::frame_of(box, basis);
  if (!solve_into(local_fit_problem(basis, box, points, values, margin_factor), 0, f)) return std::nullopt;
  if (!signs_correct(basis, f, points, values)) return std::nullopt;
  return f;
}

std::optional<LeafFunction> fit_local_components(const Basis& basis, const Box& box,
                                                 const std::vector<const double*>& points,
                                                 const std::vector<double>& components,
                                                 const std::vector<double>& values, double margin_factor,
                                                 bool drop_positive) {
  const std::size_t l = points.size(), T = components.size() / l;
  std::vector<std::size_t> argmin(l, 0);
  for (std::size_t i = 0; i < l; ++i)
    for (std::size_t k = 1; k < T; ++k)
      if (components[i * T + k] < components[i * T + argmin[i]]) argmin[i] = k;
  LeafFunction f = LeafFunction::frame_of(box, basis, T);
  std::vector<double> targets(l);
  std::vector<int> signs(l);
  for (std::size_t k = 0; k < T; ++k) {
    for (std::size_t i = 0; i < l; ++i) {
      targets[i] = components[i * T + k];
      signs[i] = values[i] > 0 ? 1 : (argmin[i] == k ? -1 : 0);
    }
    if (!solve_into(constrained_fit(basis, box, points, targets, signs, margin_of(targets, margin_factor)), k, f))
      return std::nullopt;
  }
  if (drop_positive) f.drop_positive_blocks(basis);
  if (!signs_correct(basis, f, points, values)) return std::nullopt;
  return f;
}

}  // namespace footlab::planners::approx
