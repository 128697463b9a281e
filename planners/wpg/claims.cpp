#include "planners/wpg/claims.hpp"

namespace footlab::planners::wpg {

std::vector<support::Claim> claims() {
  return {zmp_identity_claim(), smoothing_speedup_claim(), transition_model_claim()};
}

}  // namespace footlab::planners::wpg
