#pragma once
// Claim thm-2.2.1 (§2.2.1, Fig. 2.5): the machine of the SUBSET-SUM reduction reaches
// (q_p, b, 0) iff the instance has a solution, checked against an independent solver.
#include <vector>

#include "support/claim.hpp"
#include "support/experiment.hpp"

namespace footlab::reductions {

std::vector<support::Claim> subset_sum_claims();

// The sweep experiment subset-sum.reach: one random instance (`items` numbers of `bits` bits,
// a planted or a random target) decided by the smt engine under a `budget` of Z3 resource
// units and a `time_limit`; metrics: answer (reachable | unreachable | unknown), unknown (0/1,
// so that summary.csv shows whether any run ran out), agrees (with the independent solver,
// when it answered), resources, seconds.
std::vector<support::Experiment> subset_sum_experiments();

}  // namespace footlab::reductions
