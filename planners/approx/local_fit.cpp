#include "planners/approx/local_fit.hpp"

#include <algorithm>
#include <cmath>

namespace footlab::planners::approx {

QpProblem local_fit_problem(const Basis& basis, const Box& box, const std::vector<const double*>& points,
                            const std::vector<double>& values, double margin_factor) {
  const std::size_t m = basis.dimension(), K = basis.size(), l = points.size();
  const LeafFunction frame = LeafFunction::frame_of(box, basis);
  Eigen::MatrixXd Phi(static_cast<Eigen::Index>(l), static_cast<Eigen::Index>(K));
  std::vector<double> u(m), phi(K);
  double max_abs = 0;
  for (std::size_t i = 0; i < l; ++i) {
    for (std::size_t d = 0; d < m; ++d) u[d] = (points[i][d] - frame.centre[d]) * frame.inv_half[d];
    basis.evaluate(u.data(), phi.data());
    for (std::size_t k = 0; k < K; ++k) Phi(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = phi[k];
    max_abs = std::max(max_abs, std::abs(values[i]));
  }
  const Eigen::Map<const Eigen::VectorXd> c(values.data(), static_cast<Eigen::Index>(l));
  // sum_i (g(s_i) - C(s_i))^2 = w'(Phi'Phi)w - 2 (Phi'c)'w + |c|^2, i.e. 1/2 w'Gw + a'w with
  // G = 2 Phi'Phi, a = -2 Phi'c. With fewer samples than monomials Phi'Phi is singular; a ridge
  // of relative size 1e-9 makes G definite without moving the fit measurably.
  QpProblem qp;
  const Eigen::MatrixXd gram = Phi.transpose() * Phi;
  const double ridge = 1e-9 * (gram.trace() / static_cast<double>(K) + 1.0);
  qp.G = 2.0 * gram + 2.0 * ridge * Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(K), static_cast<Eigen::Index>(K));
  qp.a = -2.0 * Phi.transpose() * c;
  const double eps = margin_factor * (max_abs > 0 ? max_abs : 1.0);
  qp.N.resize(static_cast<Eigen::Index>(K), static_cast<Eigen::Index>(l));
  qp.b = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(l), eps);
  for (std::size_t i = 0; i < l; ++i) {
    const double sign = values[i] > 0 ? 1.0 : -1.0;
    qp.N.col(static_cast<Eigen::Index>(i)) = sign * Phi.row(static_cast<Eigen::Index>(i)).transpose();
  }
  return qp;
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
  const QpResult r = solve_qp(local_fit_problem(basis, box, points, values, margin_factor));
  if (r.status != QpResult::Status::optimal) return std::nullopt;
  LeafFunction f = LeafFunction::frame_of(box, basis);
  for (std::size_t k = 0; k < basis.size(); ++k) f.coefficients[k] = r.x(static_cast<Eigen::Index>(k));
  if (!signs_correct(basis, f, points, values)) return std::nullopt;
  return f;
}

}  // namespace footlab::planners::approx
