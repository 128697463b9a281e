#pragma once
// Flags of the planner commands that the Python module reads too (python/*.cpp), with the
// CLI's messages: a support foot, a transition index of SWEPT.bin.
#include <cstddef>
#include <string>

#include "planners/discrete/swept_volume.hpp"

namespace footlab::experiments {

// "left" or "right"; InputError naming `where` otherwise.
planners::robot::Side parse_side(const std::string& text, const std::string& where = "--support");

// An index of `volumes`; InputError naming --transition otherwise.
std::size_t check_transition(const planners::discrete::SweptVolumes& volumes, long long index);

}  // namespace footlab::experiments
