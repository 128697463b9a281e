#include "planners/approx/qp.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "support/error.hpp"

namespace footlab::planners::approx {

namespace {

struct ActiveSetAlgebra {
  // For the active normals N_A: H = G^-1 - G^-1 N_A (N_A' G^-1 N_A)^-1 N_A' G^-1 (the reduced
  // inverse Hessian) and N* = (N_A' G^-1 N_A)^-1 N_A' G^-1 (the pseudo-inverse of N_A).
  Eigen::MatrixXd H, Nstar;
};

ActiveSetAlgebra algebra(const Eigen::MatrixXd& Ginv, const Eigen::MatrixXd& N,
                         const std::vector<int>& active) {
  ActiveSetAlgebra out;
  if (active.empty()) {
    out.H = Ginv;
    out.Nstar.resize(0, Ginv.rows());
    return out;
  }
  Eigen::MatrixXd NA(N.rows(), static_cast<Eigen::Index>(active.size()));
  for (std::size_t j = 0; j < active.size(); ++j) NA.col(static_cast<Eigen::Index>(j)) = N.col(active[j]);
  const Eigen::MatrixXd GinvNA = Ginv * NA;
  const Eigen::MatrixXd M = NA.transpose() * GinvNA;
  out.Nstar = M.ldlt().solve(GinvNA.transpose());
  out.H = Ginv - GinvNA * out.Nstar;
  return out;
}

}  // namespace

QpResult solve_qp(const QpProblem& qp) {
  const Eigen::Index n = qp.G.rows(), p = qp.N.cols();
  ensure(qp.G.cols() == n && qp.a.size() == n && qp.N.rows() == n && qp.b.size() == p,
         "solve_qp: inconsistent dimensions");
  Eigen::LLT<Eigen::MatrixXd> llt(qp.G);
  ensure(llt.info() == Eigen::Success, "solve_qp: G is not positive definite");
  const Eigen::MatrixXd Ginv = llt.solve(Eigen::MatrixXd::Identity(n, n));

  // Scale of the tolerances: the data's magnitude.
  const double scale = 1.0 + (p ? qp.b.cwiseAbs().maxCoeff() : 0.0);
  const double feasibility_tol = 1e-12 * scale;
  const double zero_tol = 1e-14;

  QpResult result;
  Eigen::VectorXd x = -llt.solve(qp.a);  // the unconstrained minimum
  std::vector<int> active;
  std::vector<double> u;  // multipliers of the active constraints
  const int max_iterations = static_cast<int>(10 * (n + p) + 100);

  for (int iter = 0;; ++iter) {
    if (iter >= max_iterations) {
      result.status = QpResult::Status::iteration_limit;
      result.iterations = iter;
      return result;
    }
    // Step 1: the most violated constraint.
    int violated = -1;
    double worst = -feasibility_tol;
    for (Eigen::Index j = 0; j < p; ++j) {
      bool is_active = false;
      for (int a : active) is_active = is_active || a == j;
      if (is_active) continue;
      const double s = qp.N.col(j).dot(x) - qp.b(j);
      const double tol = feasibility_tol * (1.0 + qp.N.col(j).norm() * x.norm());
      if (s < worst && s < -tol) {
        worst = s;
        violated = static_cast<int>(j);
      }
    }
    if (violated < 0) {
      result.status = QpResult::Status::optimal;
      result.x = x;
      result.objective = 0.5 * x.dot(qp.G * x) + qp.a.dot(x);
      result.multipliers = Eigen::VectorXd::Zero(p);
      for (std::size_t j = 0; j < active.size(); ++j) result.multipliers(active[j]) = u[j];
      result.iterations = iter;
      return result;
    }
    const Eigen::VectorXd np = qp.N.col(violated);
    double u_new = 0;  // multiplier of the constraint being added
    // Step 2: move (primal, dual or partial) until `violated` is satisfied and added.
    for (;; ++iter) {
      if (iter >= max_iterations) {
        result.status = QpResult::Status::iteration_limit;
        result.iterations = iter;
        return result;
      }
      const ActiveSetAlgebra alg = algebra(Ginv, qp.N, active);
      const Eigen::VectorXd z = alg.H * np;
      const Eigen::VectorXd r = alg.Nstar * np;
      double t1 = std::numeric_limits<double>::infinity();
      int drop = -1;
      for (Eigen::Index j = 0; j < r.size(); ++j)
        if (r(j) > zero_tol && u[j] / r(j) < t1) {
          t1 = u[j] / r(j);
          drop = static_cast<int>(j);
        }
      const double znp = z.dot(np);
      const bool dependent = z.norm() <= 1e-12 * (1.0 + np.norm() * Ginv.norm()) || znp <= 0;
      const double t2 = dependent ? std::numeric_limits<double>::infinity()
                                  : -(np.dot(x) - qp.b(violated)) / znp;
      if (std::isinf(t1) && std::isinf(t2)) {
        result.status = QpResult::Status::infeasible;
        result.iterations = iter;
        return result;
      }
      const double t = std::min(t1, t2);
      if (!std::isinf(t2)) x += t * z;
      for (std::size_t j = 0; j < u.size(); ++j) u[j] -= t * r(static_cast<Eigen::Index>(j));
      u_new += t;
      if (t2 <= t1) {
        active.push_back(violated);
        u.push_back(u_new);
        break;
      }
      active.erase(active.begin() + drop);
      u.erase(u.begin() + drop);
    }
  }
}

}  // namespace footlab::planners::approx
