#pragma once
// Engine smt. First the exact lattice shortcut (automata/lattice_reach.hpp) when it applies;
// otherwise reachability decided exactly by an existential Presburger formula over the
// Parikh image (cf. the NP membership of §2.2.1 via integer programming), solved with Z3.
//
// Variables: one integer count c_t >= 0 per transition. Constraints:
//   flow      for every state q: sum_{t out of q} c_t - sum_{t into q} c_t = [q = source] - [q = target]
//   counters  sum_t c_t dx_t = x' - x  and  sum_t c_t dy_t = y' - y  (constants from decimal strings)
//   connected every used transition is reachable from the source through used transitions.
// Connectivity is enforced lazily by cut constraints: when Z3's model uses a set K of states
// (a weakly connected component of the used transitions) that the source does not reach, we add
//   (sum_{t inside K} c_t >= 1)  ->  (sum_{t entering K} c_t >= 1)
// which every genuine path satisfies (K does not contain the source), and solve again. Each
// round excludes the model found, the number of components is finite, so the loop ends with a
// connected model (reachable, Euler's theorem gives the path) or unsat (unreachable).
//
// Limits (0 = none): `budget` in Z3's resource units (the solver parameter rlimit, counted by
// the context across all rounds, deterministic), `time_limit` in wall-clock seconds (a thread
// of ours interrupts the context at the deadline and is joined before we return; Z3's own
// timeout parameter is not used). When a limit runs out, or Z3 answers unknown for any other
// reason, the result is unknown with the reason, never unreachable.
#include <cstdint>

#include "automata/reach.hpp"

namespace footlab::automata {

struct SmtLimits {
  std::uint64_t budget = 0;
  double time_limit = 0;
};

ReachResult reach_smt(const Machine& machine, const Configuration& source, const Configuration& target,
                      const SmtLimits& limits = {});

}  // namespace footlab::automata
