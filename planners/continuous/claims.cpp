#include "planners/continuous/claims.hpp"

namespace footlab::planners::continuous {

std::vector<support::Claim> claims() { return {planners_claim(), online_claim()}; }

}  // namespace footlab::planners::continuous
