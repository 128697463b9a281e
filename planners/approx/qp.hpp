#pragma once
// Small dense convex quadratic programs
//   minimise 1/2 x'Gx + a'x   subject to   N'x >= b   (one column of N per constraint)
// with G symmetric positive definite, solved by the dual active-set method of Goldfarb and
// Idnani (1983). The local fits of (3.7) have m+1 (or a few dozen) unknowns and at most N_max
// constraints, so every linear algebra step is recomputed densely from the active set.
#include <Eigen/Dense>

namespace footlab::planners::approx {

struct QpProblem {
  Eigen::MatrixXd G;  // n x n, symmetric positive definite
  Eigen::VectorXd a;  // n
  Eigen::MatrixXd N;  // n x p
  Eigen::VectorXd b;  // p
};

struct QpResult {
  enum class Status { optimal, infeasible, iteration_limit };
  Status status = Status::infeasible;
  Eigen::VectorXd x;          // the minimiser (optimal only)
  double objective = 0;       // 1/2 x'Gx + a'x
  Eigen::VectorXd multipliers;  // p Lagrange multipliers, >= 0 (zero for inactive constraints)
  int iterations = 0;
};

QpResult solve_qp(const QpProblem& problem);

}  // namespace footlab::planners::approx
