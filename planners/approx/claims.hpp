#pragma once
// Claims of Ch. 3 reproduced by planners/approx: thm-3.3.1 (the misclassified measure tends
// to 0 as samples grow) and swept-cube (Fig. 3.3 and its query speed).
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::approx {

std::vector<support::Claim> claims();

}  // namespace footlab::planners::approx
