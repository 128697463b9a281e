#pragma once
// The independent checker of reachability witnesses (automata/witness.hpp). It is kept simple
// on purpose: it trusts nothing that the engines computed and never expands repetitions.
// It checks that every transition id exists in the machine, that consecutive transitions share
// their state (walk and every cycle), that the walk starts at the source state and ends at the
// target state, that every cycle is closed and starts at the state the walk is in at its
// position, that positions are in range and non-decreasing, that repetitions are >= 1, and that
// source + walk displacement + sum repetitions x cycle displacement == target, exactly.
#include <string>

#include "automata/witness.hpp"

namespace footlab::automata {

struct WitnessCheck {
  bool ok = false;
  std::string failure;  // empty when ok: otherwise the first violated condition
  explicit operator bool() const { return ok; }
};

WitnessCheck check_witness(const Machine& machine, const Configuration& source, const Configuration& target,
                           const Witness& witness);

}  // namespace footlab::automata
