#include "planners/wpg/random_walk.hpp"

#include <numbers>

namespace footlab::planners::wpg {

std::vector<Placement> random_steps(support::Rng& rng, Side first_support, int transitions) {
  std::vector<Placement> steps;
  Side support = first_support;
  for (int i = 0; i < transitions; ++i) {
    const double sign = robot::lateral_sign(robot::other(support));
    steps.push_back({rng.uniform(-0.2, 0.3), sign * rng.uniform(0.12, 0.32),
                     sign * rng.uniform(-25, 25) * std::numbers::pi / 180});
    support = robot::other(support);
  }
  return steps;
}

void randomise_overlaps(support::Rng& rng, Sequence& seq) {
  for (std::size_t k = 0; k + 1 < seq.size(); ++k) seq.set_overlap(k, rng.uniform(0, seq.half_step(k).duration()));
}

}  // namespace footlab::planners::wpg
