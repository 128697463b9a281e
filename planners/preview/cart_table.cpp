#include "planners/preview/cart_table.hpp"

#include <algorithm>
#include <cmath>

#include "planners/wpg/profile.hpp"
#include "support/error.hpp"

namespace footlab::planners::preview {

Eigen::Matrix3d CartTable::A() const {
  Eigen::Matrix3d a;
  a << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  return a;
}
Eigen::Vector3d CartTable::B() const { return {dt * dt * dt / 6, dt * dt / 2, dt}; }
Eigen::RowVector3d CartTable::C() const { return {1, 0, -z_c / g}; }

PreviewController::PreviewController(CartTable model, ControllerWeights weights)
    : model_(model), weights_(weights) {
  ensure(model.dt > 0 && model.z_c > 0 && model.g > 0 && weights.horizon >= model.dt,
         "PreviewController: dt, z_c, g and the horizon must be positive");
  const int n = static_cast<int>(std::lround(weights.horizon / model.dt));
  gains_ = design_preview(model.A(), model.B(), model.C(), weights.Qe, weights.R, n);
  // The reference beyond the window taken equal to its last previewed value: f_N becomes the
  // whole remaining sum f_N + f_{N+1} + ... = K_0 - (f_1 + ... + f_{N-1}) (sum_{j>=1} f_j = K_0,
  // since the cart at rest at a constant reference is optimal), so that a held reference is
  // tracked without offset however short the horizon.
  f_ = gains_.f;
  double head = 0;
  for (std::size_t j = 0; j + 1 < f_.size(); ++j) head += f_[j];
  f_.back() = gains_.K(0) - head;
  tail_.assign(f_.size() + 1, 0.0);
  for (std::size_t j = f_.size(); j-- > 0;) tail_[j] = tail_[j + 1] + f_[j];
}

AxisTrajectory PreviewController::track(const std::vector<double>& reference, int soft_start,
                                        std::vector<double>* jerk) const {
  ensure(!reference.empty(), "PreviewController::track: empty reference");
  const std::size_t n = reference.size(), N = gains_.f.size();
  const Eigen::Matrix3d A = model_.A();
  const Eigen::Vector3d B = model_.B();
  const Eigen::RowVector3d C = model_.C(), K = gains_.K;
  AxisTrajectory out;
  if (jerk) jerk->clear();
  for (auto* v : {&out.c, &out.cd, &out.cdd, &out.p}) v->resize(n);
  Eigen::Vector3d x(reference[0], 0, 0);
  for (std::size_t k = 0; k < n; ++k) {
    out.c[k] = x[0], out.cd[k] = x[1], out.cdd[k] = x[2], out.p[k] = C * x;
    // u(k) = -K x(k) + sum_j f_j r(k + j), the reference held beyond its end.
    double u = -(K * x)(0, 0);
    const std::size_t inside = k + 1 < n ? std::min(N, n - 1 - k) : 0;
    for (std::size_t j = 1; j <= inside; ++j) u += f_[j - 1] * reference[k + j];
    u += tail_[inside] * reference[n - 1];
    if (static_cast<int>(k) < soft_start) u *= wpg::smooth_profile(static_cast<double>(k) / soft_start).v;
    if (jerk) jerk->push_back(u);
    x = A * x + B * u;
  }
  return out;
}

}  // namespace footlab::planners::preview
