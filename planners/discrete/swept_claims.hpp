#pragma once
// The claims of §5.1.2 on the swept-volume approximations: swept-volume-query (4 µs per query,
// about 2,000 times the direct evaluation of C_z) and swept-volume-offline (a bit less than
// 48 hours for all the volumes).
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::discrete {

std::vector<support::Claim> swept_claims();

}  // namespace footlab::planners::discrete
