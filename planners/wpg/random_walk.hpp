#pragma once
// Random walks for the claims and tests: steps drawn in a box of the transition domain of
// §5.1.1 (y away from the support foot, mirrored for a right support; x up to the grid's
// 0.35 m), swing heights among the gait's, overlaps in [0, T].
#include <cstdint>

#include "planners/wpg/sequence.hpp"
#include "support/rng.hpp"

namespace footlab::planners::wpg {

std::vector<Placement> random_steps(support::Rng& rng, Side first_support, int transitions);
// One via-point height per step, drawn from the gait's swing_heights (make_walk's argument).
std::vector<double> random_swing_heights(support::Rng& rng, const robot::Robot& robot, int transitions);
void randomise_overlaps(support::Rng& rng, Sequence& seq);
// The robot with a constant waist (max_waist_drop 0): the premise of (4.23), a pendulum of one
// height, under which the identity holds for any overlap; with the drops of long steps it holds
// for the overlaps the smoothing admits (no two ZMP shifts of different heights at once).
robot::Robot constant_waist(robot::Robot robot);

}  // namespace footlab::planners::wpg
