#pragma once
// A still image of the 3D view (PNG or SVG, Cairo): the scene and the robot's links at one sample,
// seen from the side and above in parallel projection, triangles painted far to near and shaded
// by their facing to a light (the same meshes as the glTF), for reports that cannot run WebGL.
#include <filesystem>
#include <string>

#include "planners/view/meshes.hpp"

namespace footlab::planners::view {

// A sample where a foot is highest above the floor (within 1 mm: every step of a flat walk), the
// one nearest the middle of the motion: the step over an obstacle, if any.
std::size_t highest_swing_sample(const robot::Robot& robot, const Motion& motion);

void render_still(const std::filesystem::path& path, const robot::Robot& robot, const Motion& motion,
                  const SceneModel& scene, std::size_t sample, const std::string& title);

}  // namespace footlab::planners::view
