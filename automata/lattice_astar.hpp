#pragma once
// A* on the lattice of configurations (q, x, y) of a 2-counter machine, the planners' way of
// answering a reachability query on the free floor: cost 1 per transition, the heuristic
// h(p) = the least k with k^2 L^2 >= |target - p|^2, L the longest displacement of a transition
// (exact integers: admissible and consistent, so the first target popped is a shortest walk).
// The lattice is infinite: a query that would never end (an unreachable target) stops after
// `max_expansions` configurations, without an answer. Weights must fit in 32 bits.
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
