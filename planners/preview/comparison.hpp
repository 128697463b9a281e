#pragma once
// Both generators on the same footsteps (docs/feasibility.md): the preview-control walk and
// the half-step walk of Ch. 4 (raw, and smoothed by the overlaps of §4.2.2), CoM and ZMP along
// one horizontal axis against time.
#include <filesystem>

#include "planners/wpg/trajectory_io.hpp"

namespace footlab::planners::preview {

// axis 0: x (forward), 1: y (lateral). Writes an SVG or a PNG (by the extension).
void plot_generators(const robot::Robot& robot, const wpg::StepsFile& steps, int axis, const std::filesystem::path& path);

}  // namespace footlab::planners::preview
