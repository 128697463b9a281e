#pragma once
// Claims that compare planners of different chapters on the same scenes.
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::compare {

std::vector<support::Claim> claims();
support::Claim planners_compared_claim();  // planners-compared, claim_planners_compared.cpp

}  // namespace footlab::planners::compare
