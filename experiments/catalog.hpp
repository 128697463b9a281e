#pragma once
// Every claim and every sweep experiment that the modules register.
#include <vector>

#include "support/claim.hpp"
#include "support/experiment.hpp"

namespace footlab::experiments {

std::vector<support::Claim> all_claims();
std::vector<support::Experiment> all_experiments();

}  // namespace footlab::experiments
