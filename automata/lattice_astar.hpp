#pragma once
// A* on the lattice of configurations (q, x, y) of a 2-counter machine, the planners' way of
// answering a reachability query on the free floor: cost 1 per transition, and the heuristic
// h = the least k >= the distance bound (k^2 L^2 >= |target - p|^2, L the longest displacement
// of a transition, exact integers) and >= the shortest walk of the graph of states from q to
// the target's state, with that walk's parity (alternating supports need an even or odd number
// of steps). Admissible and consistent: the first target popped (or generated at the popped
// f) ends a shortest walk. The lattice is infinite: a query that would never end (a target
// unreachable for a reason the heuristic does not see) stops after `max_expansions`
// configurations, without an answer; a target whose state no walk of the graph reaches is
// answered "not found" at once. Weights must fit in 31 bits, coordinates in 40.
// The result's walk is replayed by check_witness (automata/witness_check.hpp) by the caller.
#include <cstdint>
#include <vector>

#include "automata/machine.hpp"

namespace footlab::automata {

struct LatticeAstarResult {
  bool found = false;
  bool exhausted = false;           // stopped at max_expansions
  std::vector<TransitionId> walk;   // a shortest walk when found
  std::uint64_t expanded = 0;       // configurations popped
  std::uint64_t stored = 0;         // configurations with a cost
};

LatticeAstarResult lattice_astar(const Machine& machine, const Configuration& source, const Configuration& target,
                                 std::uint64_t max_expansions);

// Breadth-first layers from `source` up to `steps` transitions: for every configuration reached,
// the least number of transitions (the reachable set of Access() within that many steps).
struct LatticeLayer {
  StateId state = 0;
  std::int64_t x = 0, y = 0;
  int steps = 0;
};
std::vector<LatticeLayer> lattice_layers(const Machine& machine, const Configuration& source, int steps,
                                         std::uint64_t max_configurations);

}  // namespace footlab::automata
