#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "planners/preview/cart_table.hpp"
#include "planners/preview/lq_preview.hpp"

namespace footlab::planners::preview {
namespace {

// x(k+1) = a x + b u, y = c x, cost sum Qe (y - r)^2 + R u^2: the scalar DARE
//   b^2 P^2 + (R (1 - a^2) - q b^2) P - q R = 0,  q = c^2 Qe,
// has the positive root below; K = a b P / (R + b^2 P); f_j = b c Qe (a - b K)^(j-1) / (R + b^2 P).
void check_scalar(double a, double b, double c, double Qe, double R) {
  const double q = c * c * Qe, beta = R * (1 - a * a) - q * b * b;
  const double P = (-beta + std::sqrt(beta * beta + 4 * b * b * q * R)) / (2 * b * b);
  const double K = a * b * P / (R + b * b * P);
  Eigen::MatrixXd A(1, 1), B(1, 1);
  A << a;
  B << b;
  Eigen::RowVectorXd C(1);
  C << c;
  const PreviewGains g = design_preview(A, B, C, Qe, R, 40);
  EXPECT_NEAR(g.P(0, 0), P, 1e-12 * P);
  EXPECT_NEAR(g.K(0), K, 1e-12 * std::abs(K));
  ASSERT_EQ(g.f.size(), 40u);
  for (int j = 1; j <= 40; ++j) {
    const double f = b * c * Qe * std::pow(a - b * K, j - 1) / (R + b * b * P);
    EXPECT_NEAR(g.f[j - 1], f, 1e-11 * std::abs(g.f[0])) << "j = " << j;
  }
}

TEST(LqPreview, ScalarGainsMatchTheClosedForm) {
  check_scalar(0.9, 0.5, 2.0, 3.0, 0.7);   // stable plant
  check_scalar(1.2, 0.3, 1.0, 1.0, 1e-3);  // unstable plant, cheap control
  check_scalar(1.0, 1.0, 1.0, 1.0, 1.0);   // integrator: P = golden ratio
}

TEST(LqPreview, CartTableGainsSolveTheRiccatiEquationAndStabilise) {
  const CartTable model{0.8, 9.81, 0.005};
  const PreviewController controller(model, {});
  const PreviewGains& g = controller.gains();
  EXPECT_EQ(controller.horizon_samples(), 320);  // 1.6 s at 5 ms
  // The residual of the DARE, recomputed here from P alone.
  const Eigen::Matrix3d A = model.A(), P = g.P;
  const Eigen::Vector3d B = model.B();
  const Eigen::RowVector3d C = model.C();
  const double s = 1e-6 + B.dot(P * B);
  const Eigen::Matrix3d rhs = A.transpose() * P * A - (A.transpose() * P * B) * (B.transpose() * P * A) / s +
                              C.transpose() * C;
  EXPECT_LT((rhs - P).cwiseAbs().maxCoeff(), 1e-9 * P.cwiseAbs().maxCoeff());
  const Eigen::Matrix3d Ac = A - B * g.K;
  for (const std::complex<double>& e : Ac.eigenvalues()) EXPECT_LT(std::abs(e), 1.0);
  // The preview gains fade over the horizon (Kajita et al. 2003, Fig. 5): 1.6 s is enough.
  EXPECT_LT(std::abs(g.f.back()), 1e-3 * std::abs(g.f.front()));
}

TEST(LqPreview, ConstantReferenceIsHeldWithoutOffset) {
  const PreviewController controller({0.8, 9.81, 0.005}, {});
  std::vector<double> r(800, 0.0);
  for (std::size_t k = 200; k < r.size(); ++k) r[k] = 0.1;  // a step at 1 s
  const AxisTrajectory x = controller.track(r);
  EXPECT_NEAR(x.p.back(), 0.1, 1e-6);
  EXPECT_NEAR(x.c.back(), 0.1, 1e-4);
  EXPECT_NEAR(x.cd.back(), 0.0, 1e-4);
  // The ZMP of the cart is C x at every tick.
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_DOUBLE_EQ(x.p[k], x.c[k] - 0.8 / 9.81 * x.cdd[k]);
}

}  // namespace
}  // namespace footlab::planners::preview
