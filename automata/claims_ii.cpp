#include "automata/claims_ii.hpp"

namespace footlab::automata {

std::vector<support::Claim> claims_ii() {
  return {universal_claim(), linear_time_claim(), zero_test_claim(), fourvec_decision_claim(), app_c_claim()};
}

}  // namespace footlab::automata
