#pragma once
// Obstacle points (§5.3): the boxes' exterior surfaces covered by points, as the thesis covers
// its 3D obstacles with 250 (Setup 1) and 75 (Setup 2) points, for the swept-volume tests.
#include <vector>

#include <Eigen/Core>

#include "planners/scene/scene.hpp"

namespace footlab::planners::scene {

// The points of a regular lattice on each box's surface, at most `spacing` apart along every
// edge (each edge of length L gets ceil(L / spacing) + 1 points, corners and edges shared by two
// faces counted once). A box standing on the floor (bottom <= 0) has no points inside its
// bottom face, which no leg can reach (its bottom edges keep theirs).
std::vector<Eigen::Vector3d> box_surface_points(const Box& box, double spacing);
std::vector<Eigen::Vector3d> surface_points(const Scene& scene, double spacing);

}  // namespace footlab::planners::scene
