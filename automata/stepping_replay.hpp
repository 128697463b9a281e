#pragma once
// A walk of a machine converted from stepping capabilities (automata/stepping.hpp) replayed as
// footsteps. Each transition is a step of the input (the sequence it came from) taken from the
// orientation of the state it leaves. The replay checks, independently of the conversion:
//   1. consecutive transitions, starting at the source's state;
//   2. every transition turns the reference foot by its sequence's theta (exact rationals) and
//      its grid displacement, seen in the frame of the foot it leaves, is within rho / sqrt 2
//      (+ 1e-9 for the floating-point rotation) of the sequence's (x, y): the rounding of §2.1;
//   3. the grid end is the target, exactly (integers);
// and measures the drift: how far the input's own steps, composed in floating point from the
// source, end from the target's grid point (the accumulated rounding, at most steps x rho / sqrt 2).
#include <string>
#include <vector>

#include "automata/stepping.hpp"

namespace footlab::automata {

struct FootstepReplay {
  bool ok = false;
  std::string failure;      // the first violated condition
  double max_step_error = 0;  // over the steps, in the input's length unit
  double drift = 0;           // |end of the real steps - target|, length unit
  std::size_t steps = 0;
};

FootstepReplay replay_footsteps(const SteppingCapabilities& capabilities, const SteppingMachine& converted,
                                const Configuration& source, const Configuration& target,
                                const std::vector<TransitionId>& walk);

}  // namespace footlab::automata
