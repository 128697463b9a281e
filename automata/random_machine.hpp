#pragma once
// Random 2-counter machines for tests, benchmarks and the `reach-scaling` claim.
// Strongly connected by construction: a Hamiltonian cycle over a random order of the states,
// then random transitions up to the requested count. Weights are uniform in [-W, W]^2.
// With modulus m >= 2, every state q gets a potential r_q in [0, m) and every weight dx is
// congruent to r_q' - r_q mod m: then x - r_q mod m is invariant along every path, a hidden
// obstruction (neither a gcd nor a parity of single weights) that `unreachable_target` uses.
#include <cstdint>

#include "automata/machine.hpp"
#include "support/rng.hpp"

namespace footlab::automata {

struct RandomMachineSpec {
  std::size_t states = 10;
  std::size_t transitions = 40;  // >= states
  BigInt max_weight = 10;        // W >= 0
  std::uint64_t modulus = 0;     // 0 or 1: no invariant
};

struct RandomMachine {
  Machine machine;
  std::uint64_t modulus = 0;
  std::vector<std::uint64_t> potential;  // r_q (empty without a modulus)
};

RandomMachine random_machine(const RandomMachineSpec& spec, support::Rng& rng);

// Uniform in [-bound, bound] (bound >= 0).
BigInt random_bigint(support::Rng& rng, const BigInt& bound);

// The end of a random walk of `steps` transitions from `source` (reachable by construction).
Configuration random_walk_end(const Machine& machine, const Configuration& source, std::size_t steps,
                              support::Rng& rng);

// The end of a random walk from `source` that drifts towards +x (with probability 3/4 it takes
// the outgoing transition of largest dx) until x - x0 >= min_distance (or 10^6 steps).
Configuration drifting_walk_end(const Machine& machine, const Configuration& source, const BigInt& min_distance,
                                support::Rng& rng);

// A configuration near `near` (same counters up to a shift of x by < modulus) that the modular
// invariant rules out from `source`. Precondition: modulus >= 2.
Configuration unreachable_target(const RandomMachine& rm, const Configuration& source, const Configuration& near,
                                 support::Rng& rng);

}  // namespace footlab::automata
