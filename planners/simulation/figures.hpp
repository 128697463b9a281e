#pragma once
// Figures of a simulated walk: the planned ZMP beside the ZMP of the simulated contact forces
// (x and y), and the simulated waist height.
#include <filesystem>

#include "planners/simulation/simulator.hpp"

namespace footlab::planners::simulation {

// Writes `path` (ZMP, .svg or .png) and <stem>_waist<ext> beside it (waist height).
void plot_simulation(const SimulationTrace& trace, const robot::Robot& robot, const std::filesystem::path& path);

}  // namespace footlab::planners::simulation
