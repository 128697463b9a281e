#pragma once
// Claims of §3.5: accuracy, speed-up and offline cost of the feasibility approximation, the
// linear region of Fig. 3.7 and the gamepad experiment of §3.5.3.
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::feasibility {

std::vector<support::Claim> claims();

}  // namespace footlab::planners::feasibility
