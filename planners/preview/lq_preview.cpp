#include "planners/preview/lq_preview.hpp"

#include <Eigen/LU>

#include "support/error.hpp"

namespace footlab::planners::preview {

Eigen::MatrixXd solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, double R) {
  // Doubling: A_{k+1} = A_k (I + G_k H_k)^-1 A_k, G_{k+1} = G_k + A_k (I + G_k H_k)^-1 G_k A_k',
  // H_{k+1} = H_k + A_k' H_k (I + G_k H_k)^-1 A_k, from A_0 = A, G_0 = B R^-1 B', H_0 = Q;
  // H_k converges to P.
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Ak = A, G = B * B.transpose() / R, H = Q;
  for (int k = 0; k < 200; ++k) {
    const Eigen::MatrixXd W = (I + G * H).partialPivLu().inverse();
    const Eigen::MatrixXd A_next = Ak * W * Ak;
    const Eigen::MatrixXd G_next = G + Ak * W * G * Ak.transpose();
    const Eigen::MatrixXd H_next = H + Ak.transpose() * H * W * Ak;
    const double change = (H_next - H).cwiseAbs().maxCoeff(), scale = H_next.cwiseAbs().maxCoeff();
    Ak = A_next, G = 0.5 * (G_next + G_next.transpose()), H = 0.5 * (H_next + H_next.transpose());
    if (change <= 1e-15 * scale) return H;
  }
  throw InternalError("solve_dare: the doubling iteration did not converge");
}

PreviewGains design_preview(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::RowVectorXd& C,
                            double Qe, double R, int horizon) {
  ensure(B.cols() == 1 && C.cols() == A.cols() && horizon >= 1 && Qe > 0 && R > 0,
         "design_preview: expects a single-input single-output system, a positive horizon and weights");
  PreviewGains g;
  const Eigen::MatrixXd Q = C.transpose() * Qe * C;
  g.P = solve_dare(A, B, Q, R);
  const double s = R + (B.transpose() * g.P * B)(0, 0);
  g.K = (B.transpose() * g.P * A) / s;
  const Eigen::MatrixXd residual =
      A.transpose() * g.P * A - A.transpose() * g.P * B * g.K + Q - g.P;
  g.riccati_residual = residual.cwiseAbs().maxCoeff() / g.P.cwiseAbs().maxCoeff();
  const Eigen::MatrixXd Ac_t = (A - B * g.K).transpose();
  Eigen::VectorXd X = C.transpose() * Qe;  // (Ac')^(j-1) C' Qe
  g.f.reserve(static_cast<std::size_t>(horizon));
  for (int j = 1; j <= horizon; ++j) {
    g.f.push_back((B.transpose() * X)(0, 0) / s);
    X = Ac_t * X;
  }
  return g;
}

}  // namespace footlab::planners::preview
