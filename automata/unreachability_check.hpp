#pragma once
// Certificates of unreachability and their independent checker.
// A modular potential certificate (alpha, beta, m, phi): for every transition (u, dx, dy, v)
// between states that are reachable from the source and co-reachable to the target,
//     alpha dx + beta dy == phi(v) - phi(u)   (mod m),
// while alpha (x' - x) + beta (y' - y) != phi(q') - phi(q) (mod m). Every path from the source
// to the target stays among those states, so alpha X + beta Y - phi(state) mod m is invariant
// along it and the target is unreachable. The checker recomputes the relevant states itself.
#include <optional>
#include <string>
#include <vector>

#include "automata/machine.hpp"

namespace footlab::automata {

struct UnreachabilityCertificate {
  BigInt alpha, beta, modulus;              // modulus >= 2
  std::vector<std::optional<BigInt>> potential;  // phi per state (needed on the relevant states)
};

struct CertificateCheck {
  bool ok = false;
  std::string failure;
};

CertificateCheck check_unreachability(const Machine& machine, const Configuration& source,
                                      const Configuration& target, const UnreachabilityCertificate& certificate);

support::Json certificate_to_json(const Machine& machine, const UnreachabilityCertificate& certificate);

}  // namespace footlab::automata
