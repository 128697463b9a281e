#pragma once
// What claim hrp2-as-2cm (automata/claims_hrp2.hpp) takes from the planners: the transition
// model of §5.1.1 computed by planners/wpg, and the planners' A* on an empty floor
// (planners/discrete/free_floor.hpp). Wired here because automata may not include them.
#include "automata/claims_hrp2.hpp"

namespace footlab::experiments {

automata::Hrp2Sources hrp2_sources();

}  // namespace footlab::experiments
