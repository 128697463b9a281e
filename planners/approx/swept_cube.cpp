#include "planners/approx/swept_cube.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace footlab::planners::approx {

SweptCube SweptCube::figure_3_3(int q) {
  SweptCube s;
  const double pi = std::numbers::pi;
  for (int i = 0; i <= q; ++i) {
    const double t = static_cast<double>(i) / q;
    const double angle = pi * (1.0 - t);  // from (-0.6, 0) to (0.6, 0) through (0, 0.6)
    CubePose p;
    p.centre = {0.6 * std::cos(angle), 0.6 * std::sin(angle) - 0.3, 0.3 * std::sin(2 * pi * t)};
    const double a = pi * t / 2, b = pi * t / 4;  // R = Rz(a) Rx(b)
    const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
    p.rotation = {ca, -sa * cb, sa * sb,  //
                  sa, ca * cb,  -ca * sb,  //
                  0,  sb,       cb};
    s.poses.push_back(p);
  }
  return s;
}

double distance_to_cube(const CubePose& pose, double h, const double* x) {
  const double d0 = x[0] - pose.centre[0], d1 = x[1] - pose.centre[1], d2 = x[2] - pose.centre[2];
  const auto& R = pose.rotation;
  double sq = 0;
  for (int k = 0; k < 3; ++k) {  // local coordinate k = column k of R dotted with d
    const double local = R[k] * d0 + R[3 + k] * d1 + R[6 + k] * d2;
    const double out = std::max(std::abs(local) - h, 0.0);
    sq += out * out;
  }
  return std::sqrt(sq);
}

double SweptCube::operator()(const double* x) const {
  double best = std::numeric_limits<double>::infinity();
  for (const CubePose& p : poses) best = std::min(best, distance_to_cube(p, half_side, x));
  return best - tau;
}

}  // namespace footlab::planners::approx
