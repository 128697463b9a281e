#pragma once
// Random machines with the U-turn property (Def. 2.2.4), for the claims thm-2.2.2, app-a-linear,
// thm-2.3.2 and thm-2.3.3. Construction: a random involution of the states (pairs and a few
// fixed points); a Hamiltonian cycle over a random order of the states and random transitions,
// every transition added together with its image (q^T, -x, -y, q'^T) (condition 2); for every
// pair {q, q^T} a zero-displacement path q -> q^T, either the transition (q, 0, 0, q^T) or
// q -> r -> q^T with displacements d and -d (condition 3), again closed under the involution.
// Planted obstructions make universal reachability fail for a known reason:
//   parity_x        dx = p(q') - p(q) mod 2 for a potential p with p(q^T) = p(q): no odd cycle;
//   gcd_x           every dx a multiple of g (3 or 5);
//   second_counter  dy = c dx mod m (m in {2, 3}): every displacement satisfies y = c x mod m;
//   unreachable     an extra self-paired state with transitions out of it only.
#include <array>
#include <cstdint>
#include <string>

#include "automata/uturn.hpp"
#include "support/rng.hpp"

namespace footlab::automata {

enum class Obstruction { none, parity_x, gcd_x, second_counter, unreachable };
std::string to_string(Obstruction o);

struct RandomUturnSpec {
  std::size_t states = 6;
  std::size_t transitions = 20;  // random transitions (each with its image) beyond the cycle
  std::int64_t max_weight = 3;
  double fixed_point_probability = 0.15;  // a state with q^T = q
  double direct_uturn_probability = 0.5;  // (q, 0, 0, q^T) rather than a two-step U-turn
  Obstruction obstruction = Obstruction::none;
};

struct RandomUturnMachine {
  Machine machine;
  Involution involution;
  Obstruction obstruction = Obstruction::none;
};

RandomUturnMachine random_uturn_machine(const RandomUturnSpec& spec, support::Rng& rng);

// One item of the claim thm-2.2.2, drawn from `seed`: a small machine (3-7 states, 3-10 random
// transitions with their images, weights up to 1-3, an obstruction planted in half of them)
// and two targets at random states with counters of up to 256 bits, either sign.
struct UniversalTrial {
  RandomUturnMachine random;
  std::array<Configuration, 2> targets;
};
UniversalTrial universal_trial(std::uint64_t seed);

}  // namespace footlab::automata
