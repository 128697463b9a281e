#pragma once
// The true displacement of the leg's physical points between two configurations: what
// Theorem 4.3.1 bounds. Points are sampled densely on the five spheres and on the two
// cylinders, and the best sample of each sphere is refined by a local search on the sphere.
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "bounds/leg_model.hpp"

namespace footlab::bounds {

struct DisplacementSampler {
  // `sphere_points` points per sphere (a Fibonacci lattice), `cylinder_rings` x `ring_points`
  // points on each cylinder's lateral surface.
  DisplacementSampler(const Parameters& p, int sphere_points = 256, int cylinder_rings = 8, int ring_points = 32);

  Parameters params;
  std::array<BodySphere, 5> spheres;
  std::vector<Eigen::Vector3d> unit_sphere;        // directions
  std::vector<Eigen::Vector3d> thigh_cylinder, calf_cylinder;  // body coordinates
};

struct Displacement {
  double largest = 0;                 // over every point examined, metres
  int sphere = -1;                    // index (leg_spheres order) of the sphere attaining it
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // its body coordinates
  std::array<double, 5> per_sphere{};  // the largest displacement on each sphere
  double cylinders = 0;               // the largest on the cylinders' samples (Lemma 4.3.1:
                                      // never above the spheres')
};

// The displacement of body point b of `body` between the two poses.
double point_displacement(const LegPoses& from, const LegPoses& to, Body body, const Eigen::Vector3d& b);

Displacement largest_displacement(const DisplacementSampler& sampler, const LegPoses& from, const LegPoses& to);

}  // namespace footlab::bounds
