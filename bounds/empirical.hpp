#pragma once
// An empirical check of Theorem 4.3.1 on the leg model of Fig. 4.8: random configurations
// within the restrictions of §4.3.3 and small random perturbations (dL, dtheta); the true
// largest displacement of the leg's points must never exceed the bound.
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "bounds/displacement.hpp"
#include "bounds/leg_bound.hpp"
#include "support/rng.hpp"

namespace footlab::bounds {

struct Perturbation {
  LegConfiguration from, to;
  Eigen::Vector3d dL = Eigen::Vector3d::Zero();
  double dtheta = 0;
};

// The size of a random perturbation: exactly (dL, dtheta) (sign of dtheta random), or
// log-uniform in [max/1000, max] for each (zero with probability 1/10).
struct PerturbationSize {
  double dL = 0.05;      // metres
  double dtheta = 0.2;   // radians
  bool exact = false;
};

// A configuration within the restrictions (gamma uniform on the cap of directions with
// gamma <= gamma_max, lambda uniform in [lambda_min, lambda_max], theta uniform) and a
// perturbation of the given size, direction uniform, such that the perturbed configuration is
// also within the restrictions (rejection).
Perturbation sample_perturbation(const Parameters& p, support::Rng& rng, const PerturbationSize& size);

struct EmpiricalSample {
  Perturbation perturbation;
  double displacement = 0;    // the largest over the leg's points
  int sphere = -1;            // where (leg_spheres order; -1: a cylinder)
  double spheres = 0;         // the largest on the spheres
  double cylinders = 0;       // the largest on the cylinders' samples
  LegBound proof, printed;    // Theorem 4.3.1, both variants
};

struct EmpiricalSettings {
  std::size_t samples = 10000;
  double max_dL = 0.05;       // metres
  double max_dtheta = 0.2;    // radians
  std::uint64_t seed = 1;
  int jobs = 1;
  bool progress = false;
};

// Sample i uses derive_seed(seed, i): the result does not depend on `jobs`.
std::vector<EmpiricalSample> sample_leg_bound(const Parameters& p, const EmpiricalSettings& settings);

}  // namespace footlab::bounds
