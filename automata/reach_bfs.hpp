#pragma once
// Engine bfs (the baseline): breadth-first search over configurations (q, x, y) with
// |x - x0| <= R and |y - y0| <= R around the source (x0, y0). Exact whenever some path to the
// target stays inside the box; "unreachable" means "not reachable inside the box". The witness
// is the shortest path found (a walk without cycle insertions), replayed like every witness.
// More than `max_configurations` stored configurations is an InputError on "--box".
#include <cstdint>

#include "automata/reach.hpp"

namespace footlab::automata {

ReachResult reach_bfs(const Machine& machine, const Configuration& source, const Configuration& target,
                      std::int64_t box, std::uint64_t max_configurations);

}  // namespace footlab::automata
