#pragma once
// Claims of §2.1-2.2.1 reproduced by the automata module: reach-scaling (engine smt on random
// strongly connected machines, against bfs). thm-2.2.1 lives in reductions/subset_sum_claims.hpp;
// the claims of §2.2.2-2.3 in automata/claims_ii.hpp.
#include <vector>

#include "support/claim.hpp"

namespace footlab::automata {

std::vector<support::Claim> claims();

}  // namespace footlab::automata
