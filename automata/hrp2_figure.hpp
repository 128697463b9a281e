#pragma once
// The reachable set of a machine converted from stepping capabilities, from its initial
// configuration within a few steps, drawn on the floor: every grid cell that the reference foot
// reaches (in any state) coloured by the least number of transitions (breadth-first layers of
// automata/lattice_astar.hpp), with the positions the input's own steps reach after one and two
// steps as dots (the real, unrounded robot). Lengths in the input's unit.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "automata/stepping.hpp"

namespace footlab::automata {

struct ReachableFigure {
  std::vector<std::uint64_t> configurations;  // index k: configurations first reached after k steps
  std::vector<std::uint64_t> cells;           // index k: grid points first reached after k steps
};

ReachableFigure draw_reachable_set(const SteppingCapabilities& capabilities, const SteppingMachine& converted,
                                   int steps, const std::filesystem::path& path);

}  // namespace footlab::automata
