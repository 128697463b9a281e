#pragma once
// `footlab reduce subset-sum --solve`, shared by the CLI and the Python module: the reduction's
// query decided by the smt engine (automata/reach.hpp) and its witness decoded to the subset
// (Thm 2.2.1), the decoding checked against the instance.
#include "automata/reach.hpp"
#include "reductions/subset_sum.hpp"

namespace footlab::reductions {

// {"answer", "reachable" (null when unknown), "unknown_reason"?, "resources", "seconds",
// "subset" (1-based indices of the chosen items, null unless reachable)}. `limited` holds the
// smt limits (budget, time_limit); its machine, source and target are the reduction's.
support::Json solve_subset_sum(const SubsetSumInstance& instance, const SubsetSumReduction& reduction,
                               const automata::ReachQuery& limited);

}  // namespace footlab::reductions
