#pragma once
// The pre-flat implementation of App. A and of conditions 1-2 (bench/automata/app_a_baseline.cpp),
// the baseline of BM_AppendixA.
#include "automata/universal.hpp"
#include "automata/uturn.hpp"

namespace footlab::automata::baseline {

UniversalResult decide_universal(const Machine& machine, StateId q0);
bool check_involution(const Machine& machine, const Involution& involution);

}  // namespace footlab::automata::baseline
