#include "bounds/empirical.hpp"

#include <algorithm>
#include <cmath>

#include "support/error.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"

namespace footlab::bounds {

using Eigen::Vector3d;

namespace {

Vector3d random_direction(support::Rng& rng) {
  const double z = rng.uniform(-1, 1);
  const double a = rng.uniform(-kPi, kPi);
  const double r = std::sqrt(1 - z * z);
  return {r * std::cos(a), r * std::sin(a), z};
}

double magnitude(support::Rng& rng, double max, bool exact) {
  if (exact) return max;
  if (max <= 0 || rng.coin(0.1)) return 0;
  return max * std::pow(10.0, rng.uniform(-3, 0));
}

}  // namespace

Perturbation sample_perturbation(const Parameters& p, support::Rng& rng, const PerturbationSize& size) {
  for (int attempt = 0; attempt < 100000; ++attempt) {
    Perturbation s;
    const double cos_gamma = rng.uniform(std::cos(p.gamma_max), 1);
    const double sin_gamma = std::sqrt(1 - cos_gamma * cos_gamma);
    const double azimuth = rng.uniform(-kPi, kPi);
    const double lambda = rng.uniform(p.lambda_min, p.lambda_max);
    const double length = 2 * p.l * std::sin(lambda / 2);
    s.from.L = length * Vector3d(sin_gamma * std::cos(azimuth), sin_gamma * std::sin(azimuth), -cos_gamma);
    s.from.theta = rng.uniform(-kPi, kPi);
    s.dL = magnitude(rng, size.dL, size.exact) * random_direction(rng);
    s.dtheta = magnitude(rng, size.dtheta, size.exact) * (rng.coin(0.5) ? 1 : -1);
    s.to.L = s.from.L + s.dL;
    s.to.theta = s.from.theta + s.dtheta;
    if (within_restrictions(p, s.from) && within_restrictions(p, s.to)) return s;
  }
  throw InternalError("sample_perturbation: no perturbed configuration within the restrictions in 100000 attempts");
}

std::vector<EmpiricalSample> sample_leg_bound(const Parameters& p, const EmpiricalSettings& settings) {
  const DisplacementSampler sampler(p);
  const LegBoundModel proof(p, Variant::proof), printed(p, Variant::printed);
  std::vector<EmpiricalSample> out(settings.samples);
  support::Progress progress("thm-4.3.1 samples", settings.samples, settings.progress);
  support::parallel_for(settings.samples, settings.jobs, [&](std::size_t i) {
    support::Rng rng(support::derive_seed(settings.seed, i));
    EmpiricalSample& e = out[i];
    e.perturbation = sample_perturbation(p, rng, PerturbationSize{settings.max_dL, settings.max_dtheta, false});
    const auto from = inverse_kinematics(p, e.perturbation.from);
    const auto to = inverse_kinematics(p, e.perturbation.to);
    ensure(from && to, "sample_leg_bound: a configuration within the restrictions has no inverse kinematics");
    const Displacement d = largest_displacement(sampler, *from, *to);
    e.displacement = d.largest;
    e.sphere = d.sphere;
    e.cylinders = d.cylinders;
    e.spheres = *std::max_element(d.per_sphere.begin(), d.per_sphere.end());
    const double dL = e.perturbation.dL.norm(), dtheta = std::fabs(e.perturbation.dtheta);
    e.proof = leg_bound(proof, dL, dtheta);
    e.printed = leg_bound(printed, dL, dtheta);
    progress.advance();
  });
  progress.finish();
  return out;
}

}  // namespace footlab::bounds
