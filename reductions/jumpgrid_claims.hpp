#pragma once
// Claim thm-2.4 (§2.4, App. D): the 2D discrete jump shortest path problem is NP-hard, by a
// reduction from 3-SAT whose distance equals ref iff the formula is satisfiable.
#include <vector>

#include "support/claim.hpp"

namespace footlab::reductions {

std::vector<support::Claim> jumpgrid_claims();

}  // namespace footlab::reductions
