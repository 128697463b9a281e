#pragma once
// How far Theorem 4.3.1 is from tight: the largest true displacement of a point of the leg
// over configurations (within the restrictions, before and after) and perturbation directions,
// for a given (||dL||, |dtheta|), found by Ipopt from the best of many random samples.
#include <cstdint>

#include "bounds/empirical.hpp"

namespace footlab::bounds {

struct TightnessQuery {
  double dL = 0.01;       // ||dL||, metres
  double dtheta = 0.05;   // |dtheta|, radians
  std::size_t random_samples = 400;  // candidates drawn uniformly; the best seed Ipopt
  int starts = 3;                    // Ipopt runs, from the best candidates
  std::uint64_t seed = 1;
  int jobs = 1;           // for the random candidates (Ipopt runs one at a time)
};

struct TightnessResult {
  double dL = 0, dtheta = 0;
  double best_sampled = 0;   // the largest displacement among the random candidates
  double worst_found = 0;    // the largest after Ipopt (re-evaluated by the sampler)
  int sphere = -1;           // where it is attained
  Perturbation at;           // the configuration and perturbation attaining it
  LegBound proof, printed;   // Theorem 4.3.1 at (dL, dtheta)
  int ipopt_runs = 0, ipopt_converged = 0;
  int ipopt_rejected = 0;  // answers outside the restrictions (not counted)
};

TightnessResult maximise_displacement(const Parameters& p, const TightnessQuery& q);

}  // namespace footlab::bounds
