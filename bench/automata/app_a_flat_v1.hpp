#pragma once
// The flat-layout implementation of App. A before the two-level layout (bench/automata/
// app_a_flat_v1.cpp), the second baseline of bench_automata.
#include "automata/universal.hpp"
#include "automata/uturn.hpp"

namespace footlab::automata::flat_v1 {

// Layout, conditions 1-2 and steps 1-4, as `FlatMachine` + check_involution + decide_universal
// do today: true iff conditions 1-2 hold and the machine is universal from state 0.
bool appendix_a(const Machine& machine, const Involution& involution);

}  // namespace footlab::automata::flat_v1
