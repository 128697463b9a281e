#pragma once
// Linear-quadratic optimal preview control of a discrete system (Katayama et al. 1985, the
// design of Kajita et al. 2003): x(k+1) = A x(k) + B u(k), y(k) = C x(k), with the reference
// r known `horizon` samples ahead, minimising  sum_k Qe (y(k) - r(k))^2 + R u(k)^2.
// The optimal control is
//   u(k) = -K x(k) + sum_{j=1..N} f_j r(k + j),
//   K   = (R + B'PB)^-1 B'PA,
//   f_j = (R + B'PB)^-1 B' (Ac')^(j-1) C' Qe,  Ac = A - BK,
// with P the stabilising solution of the discrete algebraic Riccati equation
//   P = A'PA - A'PB (R + B'PB)^-1 B'PA + C' Qe C.
// (Scalar input and output: the cart-table of each horizontal axis.)
#include <vector>

#include <Eigen/Core>

namespace footlab::planners::preview {

// The stabilising solution of the DARE with Q = C' Qe C, by the structure-preserving doubling
// algorithm (quadratic convergence); InternalError if it does not converge.
Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, double R);

struct PreviewGains {
  Eigen::MatrixXd P;               // the Riccati solution
  Eigen::RowVectorXd K;            // state feedback
  std::vector<double> f;           // f_1 .. f_N, the preview gains
  double riccati_residual = 0;     // max |P - (A'PA - ... + Q)|, relative to max |P|
};

PreviewGains design_preview(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::RowVectorXd& C,
                            double Qe, double R, int horizon);

}  // namespace footlab::planners::preview
