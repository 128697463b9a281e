#pragma once
// Claims of planners/simulation: walk-in-simulation (claims.cpp).
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::simulation {

support::Claim walk_in_simulation_claim();
std::vector<support::Claim> claims();

}  // namespace footlab::planners::simulation
