#pragma once
// The replanning experiment of §5.4, registered in experiments/catalog.cpp: ch5-replanning.
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::replanning {

std::vector<support::Claim> claims();

}  // namespace footlab::planners::replanning
