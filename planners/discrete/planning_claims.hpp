#pragma once
// The thesis's planning experiments of Ch. 5 (§5.3, §5.4), registered in experiments/catalog.cpp:
// ch5-rrt-vs-astar, ch5-1000-trials, ch5-alternation, ch5-smoothing, ch5-stepping-over.
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::discrete {

std::vector<support::Claim> planning_claims();

support::Claim rrt_vs_astar_claim();
support::Claim thousand_trials_claim();
support::Claim alternation_claim();
support::Claim smoothing_claim();
support::Claim stepping_over_claim();

}  // namespace footlab::planners::discrete
