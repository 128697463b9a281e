#pragma once
// Random walks for the claims and tests: steps drawn in a box of the transition domain of
// §5.1.1 (y away from the support foot, mirrored for a right support), overlaps in [0, T].
#include <cstdint>

#include "planners/wpg/sequence.hpp"
#include "support/rng.hpp"

namespace footlab::planners::wpg {

std::vector<Placement> random_steps(support::Rng& rng, Side first_support, int transitions);
void randomise_overlaps(support::Rng& rng, Sequence& seq);

}  // namespace footlab::planners::wpg
