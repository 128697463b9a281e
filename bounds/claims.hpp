#pragma once
// The claims of §4.3 that footlab reproduces (table-4.1, thm-4.3.1-empirical, bound-tightness)
// and the sweep experiment bounds.covering.
#include <vector>

#include "support/claim.hpp"
#include "support/experiment.hpp"

namespace footlab::bounds {

std::vector<support::Claim> claims();
std::vector<support::Experiment> experiments();

// The claims one by one (claims() lists them).
support::Claim table_claim();
support::Claim empirical_claim();
support::Claim tightness_claim();

}  // namespace footlab::bounds
