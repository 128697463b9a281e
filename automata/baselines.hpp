#pragma once
// What app-a-linear and bench_automata time beside App. A (Thm 2.2.2), in the same loop, to
// tell the cost of the algorithm from the cost of the machine it runs on.
#include <cstdint>
#include <vector>

#include "automata/machine.hpp"

namespace footlab::automata {

// One pass reading both weights (their parity) of every transition of the machine: the floor of
// any algorithm that looks at its input.
long scan_weights(const Machine& machine);

// The least work of any linear-time search of a machine given, as ours are, as a list of
// transitions in no order: one pass reading every transition's states and the parity of its x
// weight, a counting sort of the edges by source state into 4-byte entries (target and parity),
// and one breadth-first search from q0. App. A does all of this and more (it also lays out the
// weights and the reverse adjacency, checks conditions 1-2 and searches the doubled graph and
// the reverse graph), so how this floor's time per transition grows with the machine is what
// the memory hierarchy alone imposes on a pass of that kind.
class SearchFloor {
 public:
  struct Result {
    std::size_t reached = 0;    // states reachable from q0
    std::size_t odd_edges = 0;  // transitions out of them with an odd x weight
  };
  // Reuses the memory of the previous run (as app-a-linear's layout does).
  Result run(const Machine& machine, StateId q0);

 private:
  std::vector<std::uint32_t> row_start_, edges_, queue_;
  std::vector<std::uint64_t> seen_;
};

}  // namespace footlab::automata
