#pragma once
// The animated glTF 2.0 of a motion and its scene, written by tinygltf (docs/viewer.md): a root
// node "world" that turns footlab's z-up frame into glTF's y-up one; under it one node per link
// of the robot (named by robot::link_name, its mesh the link's collision shape in the link's
// frame) whose translation and rotation channels hold the link's world frame at every sample
// time of the motion, one node per scene mesh and trace, and per timed group (boxes that move or
// appear) a node whose scale steps between 1 and 1e-6 (STEP channel) to show it in its interval.
#include <filesystem>
#include <string>

#include <tiny_gltf.h>

#include "planners/view/meshes.hpp"
#include "planners/view/motion.hpp"

namespace footlab::planners::view {

tinygltf::Model walk_gltf(const robot::Robot& robot, const Motion& motion, const SceneModel& scene);
std::string glb_bytes(const tinygltf::Model& model);  // the binary form (.glb)
void write_glb(const std::filesystem::path& path, const tinygltf::Model& model);  // atomic

}  // namespace footlab::planners::view
