#pragma once
// Claim thm-2.2.1 (§2.2.1, Fig. 2.5): the machine of the SUBSET-SUM reduction reaches
// (q_p, b, 0) iff the instance has a solution, checked against an independent solver.
#include <vector>

#include "support/claim.hpp"

namespace footlab::reductions {

std::vector<support::Claim> subset_sum_claims();

}  // namespace footlab::reductions
