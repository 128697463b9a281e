#pragma once
// From a Parikh vector to a compressed witness (automata/witness.hpp).
// `counts` gives how often each transition is used. Precondition (what the smt encoding
// guarantees): flow conservation with one more exit at the source state and one more entry at
// the target state (equal states: a circulation), and every used transition reachable from the
// source through used transitions. Then an Eulerian path of the multigraph exists, and we
// build it compressed: a simple source -> target path, the rest decomposed into simple cycles
// (each step zeroes one count, so at most |T| cycles), one copy of each cycle spliced into the
// walk where it first touches it, the other repetitions inserted as a counted cycle.
// Violated preconditions are an InternalError.
#include <vector>

#include "automata/witness.hpp"

namespace footlab::automata {

Witness witness_from_counts(const Machine& machine, StateId source, StateId target, const std::vector<BigInt>& counts);

}  // namespace footlab::automata
