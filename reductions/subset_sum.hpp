#pragma once
// SUBSET-SUM (Def. 2.2.3) and its reduction to 2-counter machine reachability (Fig. 2.5,
// Thm 2.2.1). The machine has states q0 .. qp and, for each item a_i, two transitions from
// q_{i-1} to q_i: "take" (a_i, 0) and "skip" (0, 0). Only the first counter is used.
// (q_p, b, 0) is reachable from (q0, 0, 0) iff some subset of the items sums to b: a path
// from q0 to q_p takes exactly one of the two transitions per item.
#include <optional>
#include <vector>

#include "automata/machine.hpp"
#include "automata/witness.hpp"

namespace footlab::reductions {

using support::BigInt;

struct SubsetSumInstance {
  std::vector<BigInt> items;  // a_1 .. a_p (any sign)
  BigInt target;              // b
};

struct SubsetSumReduction {
  automata::Machine machine;
  automata::Configuration source;  // (q0, 0, 0)
  automata::Configuration target;  // (q_p, b, 0)
};

SubsetSumReduction reduce_subset_sum(const SubsetSumInstance& instance);

// Transition ids of item i (0-based) in the reduction's machine.
inline automata::TransitionId take_transition(std::size_t i) { return 2 * i; }
inline automata::TransitionId skip_transition(std::size_t i) { return 2 * i + 1; }

// The subset that a witness of the reduction's machine encodes (chosen[i] = item i taken);
// nullopt if the witness is not a plain q0 -> q_p walk of that machine.
std::optional<std::vector<bool>> decode_subset(const SubsetSumInstance& instance, const automata::Witness& witness);

// sum of the chosen items
BigInt subset_total(const SubsetSumInstance& instance, const std::vector<bool>& chosen);

}  // namespace footlab::reductions
