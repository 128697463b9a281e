#pragma once
// The claims of Ch. 4.2 and §5.1.1 that the walking pattern generator reproduces:
// eq-4.23, smoothing-speedup, transition-model.
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::wpg {

std::vector<support::Claim> claims();

support::Claim zmp_identity_claim();       // claim_zmp_identity.cpp
support::Claim smoothing_speedup_claim();  // claim_smoothing.cpp
support::Claim transition_model_claim();   // claim_transition_model.cpp

}  // namespace footlab::planners::wpg
