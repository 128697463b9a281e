#pragma once
// Figures of a simulated walk: the planned ZMP beside the ZMP of the simulated contact forces
// (x and y), the simulated waist height and the waist's tilt.
#include <filesystem>

#include "planners/simulation/simulator.hpp"

namespace footlab::planners::simulation {

// Writes `path` (ZMP, .svg or .png) and beside it <stem>_waist<ext> (waist height) and
// <stem>_tilt<ext> (waist tilt).
void plot_simulation(const SimulationTrace& trace, const robot::Robot& robot, const std::filesystem::path& path);

}  // namespace footlab::planners::simulation
