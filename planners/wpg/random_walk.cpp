#include "planners/wpg/random_walk.hpp"

#include <numbers>

namespace footlab::planners::wpg {

std::vector<Placement> random_steps(support::Rng& rng, Side first_support, int transitions) {
  std::vector<Placement> steps;
  Side support = first_support;
  for (int i = 0; i < transitions; ++i) {
    const double sign = robot::lateral_sign(robot::other(support));
    steps.push_back({rng.uniform(-0.2, 0.35), sign * rng.uniform(0.12, 0.32),
                     sign * rng.uniform(-25, 25) * std::numbers::pi / 180});
    support = robot::other(support);
  }
  return steps;
}

std::vector<double> random_swing_heights(support::Rng& rng, const robot::Robot& robot, int transitions) {
  const std::vector<double>& H = robot.gait.swing_heights;
  std::vector<double> h;
  for (int i = 0; i < transitions; ++i) h.push_back(H[rng.below(H.size())]);
  return h;
}

robot::Robot constant_waist(robot::Robot robot) {
  robot.gait.max_waist_drop = 0;
  return robot;
}

void randomise_overlaps(support::Rng& rng, Sequence& seq) {
  for (std::size_t k = 0; k + 1 < seq.size(); ++k) seq.set_overlap(k, rng.uniform(0, seq.half_step(k).duration()));
}

}  // namespace footlab::planners::wpg
