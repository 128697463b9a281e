#pragma once
// The cart-table model of Kajita et al. (2003) along one horizontal axis, discrete at dt: state
// (c, c', c''), input the jerk u, output the ZMP of the cart on the table at height z_c,
//   p = c - (z_c / g) c''.
// The preview controller drives p to a reference known `horizon` seconds ahead.
#include <vector>

#include <Eigen/Core>

#include "planners/preview/lq_preview.hpp"

namespace footlab::planners::preview {

struct CartTable {
  double z_c = 0.8, g = 9.81, dt = 0.005;
  Eigen::Matrix3d A() const;          // exact discretisation of c''' = u held over dt
  Eigen::Vector3d B() const;
  Eigen::RowVector3d C() const;       // p = C x
};

struct ControllerWeights {
  double Qe = 1.0, R = 1e-6;  // Kajita et al. 2003's weights
  double horizon = 1.6;       // s
};

// One axis of the CoM and its ZMP at every tick.
struct AxisTrajectory {
  std::vector<double> c, cd, cdd, p;
};

class PreviewController {
 public:
  PreviewController(CartTable model, ControllerWeights weights);
  const CartTable& model() const { return model_; }
  const ControllerWeights& weights() const { return weights_; }
  const PreviewGains& gains() const { return gains_; }
  int horizon_samples() const { return static_cast<int>(gains_.f.size()); }

  // From the cart at rest at `reference[0]`, one tick per reference sample; the reference
  // is held at its last value beyond its end. With soft_start > 0 ticks, the jerk the controller
  // asks for is applied times F's profile B(k / soft_start) (§4.3.2) over the first soft_start
  // ticks, so that it rises from 0 without a jump where the cart leaves rest.
  // `jerk`, when given, receives the jerk applied over [k dt, (k + 1) dt] at every tick k.
  AxisTrajectory track(const std::vector<double>& reference, int soft_start = 0, std::vector<double>* jerk = nullptr) const;

 private:
  CartTable model_;
  ControllerWeights weights_;
  PreviewGains gains_;
  std::vector<double> f_;     // the preview gains applied: f_1 .. f_{N-1}, then the terminal gain
  std::vector<double> tail_;  // tail_[m] = f_{m+1} + ... + f_N: the gain of the held last reference
};

}  // namespace footlab::planners::preview
