#pragma once
// Random scenarios of the ch5-replanning claim: a corridor 4 m x 2.4 m, two boxes at its sides,
// and two events at random times, each moving a side box onto the path or adding a box there,
// two to three steps ahead of the step the robot executes at that time (on the first plan); a
// box is a block on the floor or a bar 5 cm above it (Fig. 5.8, 5.11).
#include <cstdint>

#include "planners/discrete/simple_setup.hpp"
#include "planners/replanning/scenario.hpp"

namespace footlab::planners::replanning {

// Deterministic in `seed`; `base` gives the first plan that places the events (the run's own
// first plan with the same seed).
Scenario random_scenario(const discrete::SimpleSetup& base, std::uint64_t seed);

}  // namespace footlab::planners::replanning
