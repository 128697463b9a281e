#pragma once
// Claims of §2.2.2-2.3 and Appendices A-C: thm-2.2.2, app-a-linear, thm-2.3.1, thm-2.3.2, thm-2.3.3.
#include <vector>

#include "support/claim.hpp"

namespace footlab::automata {

std::vector<support::Claim> claims_ii();

support::Claim universal_claim();       // thm-2.2.2
support::Claim linear_time_claim();     // app-a-linear
support::Claim zero_test_claim();       // thm-2.3.1
support::Claim fourvec_decision_claim();  // thm-2.3.2
support::Claim app_c_claim();           // thm-2.3.3

}  // namespace footlab::automata
