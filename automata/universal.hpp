#pragma once
// Universal reachability (Def. 2.2.2) for machines with the U-turn property, in time linear in
// the binary size of the machine: the four steps of Appendix A (proof of Thm 2.2.2).
//   1. every state reachable from q0; restrict to the strongly connected component of q0;
//   2. an odd x-displacement cycle at q0: BFS on the doubled graph (q, parity) of Fig. A.1;
//   3. g = gcd of the x-weights of the component, with Bezout coefficients; g must be 1;
//   4. a closed walk of displacement (1, a) gives the shear (x, y) -> (x, y - a x); steps 2-3
//      again on the sheared y-weights.
// The decision uses conditions 1-2 of the U-turn property only through the theorem: the caller
// checks them (automata/uturn.hpp); condition 3 is assumed, and only the witness construction
// needs the U-turn paths (asked to the engine, automata/uturn.hpp UturnPaths).
//
// A "true" answer yields, for any target, a compressed witness (automata/witness.hpp): closed
// walks at q0 repeated by big-integer counts, then a walk q0 -> target state, built from the
// generators of the proof (see universal_witness) without ever expanding a U-turn path, and
// replayed symbolically by check_witness.
#include <string>
#include <utility>
#include <vector>

#include "automata/flat_machine.hpp"
#include "automata/uturn.hpp"

namespace footlab::automata {

enum class UniversalStep { none, unreachable_state, no_odd_x, gcd_x, no_odd_y, gcd_y };
std::string to_string(UniversalStep step);

// One coordinate's steps 2-3: an odd closed walk at q0 and sum c_t w_t = gcd.
struct CoordinateCertificate {
  Path odd_cycle;                                       // closed walk at q0, odd weight (if any)
  BigInt odd_weight;                                    // its weight in this coordinate
  BigInt gcd;                                           // of the weights of the component
  std::vector<std::pair<TransitionId, BigInt>> bezout;  // sum coefficient x weight = gcd
};

struct UniversalResult {
  bool universal = false;
  UniversalStep failed_step = UniversalStep::none;
  std::string reason;
  StateId source = 0;
  std::vector<char> in_component;  // strongly connected component of q0 (step 1)
  std::size_t component_states = 0, component_transitions = 0;
  CoordinateCertificate x, y;      // y: of the sheared weights y - a x
  BigInt shear;                    // a of step 4
  double seconds = 0;
};

UniversalResult decide_universal(const Machine& machine, StateId q0);
// The same on a machine already laid out flat (automata/flat_machine.hpp).
UniversalResult decide_universal(const FlatMachine& machine, StateId q0);
support::Json universal_result_to_json(const Machine& machine, const UniversalResult& result);

// Precondition: result.universal. A witness from (q0, 0, 0) to `target` (any state, any
// integers): at most 2 + (number of Bezout terms) repeated closed walks, each made of at most
// four U-turn paths (compressed) and tree paths, so its size is polynomial in the machine and
// in the bits of the target, and its counts are linear in those bits.
Witness universal_witness(const Machine& machine, const UniversalResult& result, UturnPaths& uturn,
                          const Configuration& target);

}  // namespace footlab::automata
