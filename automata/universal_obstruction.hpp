#pragma once
// When universal reachability fails (Def. 2.2.2, the steps of Appendix A), which configurations
// are unreachable, each with a certificate that check_unreachability replays
// (automata/unreachability_check.hpp):
//   - step 1 (a state not reachable from q0): (q, 0, 0) for every such state; the checker's own
//     closure of the states reachable from q0 proves it (any certificate of modulus 2 is accepted
//     then, since no path of the graph reaches q);
//   - steps 2-4 (a parity or gcd obstruction on x or on the sheared y - a x): the unit moves
//     (q0, u, v), (u, v) in {-2..2}^2 \ {0}, asked to the smt engine; those answered unreachable
//     come with the lattice shortcut's modular potential (or, from Z3, with none: counted apart).
#include <string>
#include <vector>

#include "automata/reach.hpp"
#include "automata/universal.hpp"

namespace footlab::automata {

struct UnreachableConfiguration {
  Configuration target;
  std::string why;                                       // "not reachable in the graph", "x = 1 mod 2 ...", ...
  std::optional<UnreachabilityCertificate> certificate;  // replayed by check_unreachability
  bool certified = false;                                // the certificate replayed
};

// Precondition: !result.universal. At most `max_examples` configurations.
std::vector<UnreachableConfiguration> unreachable_examples(const Machine& machine, const UniversalResult& result,
                                                           std::size_t max_examples = 8);

}  // namespace footlab::automata
