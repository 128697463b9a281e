#pragma once
// Claims of Ch. 6 reproduced by the continuous planner (§6.8).
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::continuous {

std::vector<support::Claim> claims();
support::Claim planners_claim();  // ch6-planners, claim_planners.cpp
support::Claim online_claim();    // ch6-online, claim_online.cpp

}  // namespace footlab::planners::continuous
