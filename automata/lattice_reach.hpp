#pragma once
// An exact shortcut of the smt engine for the common case of walking machines: source and
// target states in the same strongly connected component S, whose closed walks have
// displacements that positively span R^2 (as they do when the robot can walk in every
// direction). Then the displacements of closed walks through the source form a monoid that
// is the whole lattice L they generate (if -g is in the cone of the others, -g = (D-1) g +
// sum of others), every path from q to q' stays in S, and any two such paths differ by an
// element of L. Hence (q', x', y') is reachable iff (x' - x, y' - y) - w(P0) lies in L, P0
// being any path q -> q'. L is computed from the closed walks C_e = out(u) e in(v) (out/in:
// BFS trees from/to the source) and R_v = out(v) in(v), which generate it, by a 2x2 Hermite
// normal form with sparse coefficient tracking.
// Certificates both ways: reachable -> a compressed witness (P0 with the closed walks inserted
// at the source, with non-negative counts); unreachable -> a modular potential
// (automata/unreachability_check.hpp) derived from the lattice basis.
#include <optional>

#include "automata/unreachability_check.hpp"
#include "automata/witness.hpp"

namespace footlab::automata {

struct LatticeDecision {
  bool reachable = false;
  std::optional<Witness> witness;                       // when reachable
  std::optional<UnreachabilityCertificate> certificate;  // when unreachable
};

// nullopt when the shortcut does not apply (then the Z3 encoding decides).
std::optional<LatticeDecision> reach_by_lattice(const Machine& machine, const Configuration& source,
                                                const Configuration& target);

}  // namespace footlab::automata
