#pragma once
// The swept cube of Fig. 3.3 (reading documented in docs/approx.md): a cube moving along a
// discretized trajectory c_0, ..., c_q, and C(x) = min_i dist(x, c_i) - tau.
#include <array>
#include <vector>

namespace footlab::planners::approx {

struct CubePose {
  std::array<double, 3> centre;
  std::array<double, 9> rotation;  // row-major; columns are the cube's axes in the world
};

struct SweptCube {
  double half_side = 0.2;  // the cube has side 0.4
  double tau = 0.05;       // the margin
  std::vector<CubePose> poses;  // c_0 ... c_q

  // Our trajectory in [-1,1]^3: an arc of radius 0.6 around the z axis with a vertical wave,
  // turning the cube a quarter turn about z and an eighth of a turn about x on the way.
  static SweptCube figure_3_3(int q = 200);

  // C(x) = min_i dist(x, c_i) - tau, by direct evaluation (the costly baseline).
  double operator()(const double* x) const;
};

// Euclidean distance from x to the solid cube of half side h at `pose` (0 inside).
double distance_to_cube(const CubePose& pose, double half_side, const double* x);

}  // namespace footlab::planners::approx
