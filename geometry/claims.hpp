#pragma once
// Claims of Chapter 6 reproduced by the geometry module:
//   flea-greedy  §6.1, Fig. 6.2: shortest weakly collision-free disk path + greedy jumps is
//                close to optimal in practice (first open question of §6.1, measured).
//   thm-6.2.1    §6.2–6.5, Thms 6.2.1 and 6.5.1: feasible steps <-> weakly collision-free Φ
//                paths, both directions run as algorithms on random instances.
#include <vector>

#include "support/claim.hpp"

namespace footlab::geometry {

std::vector<support::Claim> claims();

// The two claims' bodies (claims_flea.cpp, claims_phi.cpp).
support::ClaimResult run_flea_greedy(const support::ClaimContext& ctx);
support::ClaimResult run_thm_6_2_1(const support::ClaimContext& ctx);

}  // namespace footlab::geometry
