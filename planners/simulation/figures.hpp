#pragma once
// Figures of a simulated walk: the planned ZMP beside the ZMP of the simulated contact forces
// (x and y), the simulated waist height and the waist's tilt.
#include <array>
#include <filesystem>
#include <optional>

#include "planners/simulation/simulator.hpp"

namespace footlab::planners::simulation {

// Writes `path` (ZMP, .svg or .png) and beside it <stem>_waist<ext> (waist height) and
// <stem>_tilt<ext> (waist tilt).
void plot_simulation(const SimulationTrace& trace, const robot::Robot& robot, const std::filesystem::path& path);

// The planned ZMP and the simulated one of the same motion with the stabilizer and open loop:
// `path` the lateral (y) components, <stem>_x<ext> the forward (x) ones; over `window` (s) if given.
void plot_zmp_with_and_without_stabilizer(const SimulationTrace& stabilized, const SimulationTrace& open_loop,
                                          const std::filesystem::path& path,
                                          const std::optional<std::array<double, 2>>& window = std::nullopt);

}  // namespace footlab::planners::simulation
