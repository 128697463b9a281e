#pragma once
// Claim fast-gait: footlab's robot walks the longest straight strides at the speed of the public
// implementation of the thesis's generator (Perrin's: 1.30 s a step), with every check of a
// sampled walk passing (planners/wpg/motion_report.hpp), beside the smoothed half-steps of §4.2.2
// on the same steps.
#include <vector>

#include "support/claim.hpp"

namespace footlab::planners::preview {

std::vector<support::Claim> claims();

}  // namespace footlab::planners::preview
