#pragma once
// Pictures of an approximation. 2D: the leaf boxes, the samples and the zero level (like
// Figs. 3.3 and 3.4). 3D: the zero-level surface f = 0 extracted by marching tetrahedra on a
// grid, written as a Wavefront OBJ mesh, and a shaded orthographic picture of it.
#include <array>
#include <filesystem>
#include <vector>

#include "planners/approx/box.hpp"
#include "planners/approx/compiled.hpp"

namespace footlab::planners::approx {

// The box of every leaf, indexed by leaf number.
std::vector<Box> leaf_boxes(const ApproximationData& data);

struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// f = 0 on a resolution^3 grid over the box (each grid cube cut into six tetrahedra).
Mesh zero_level_mesh(const CompiledApproximation& f, int resolution);
void write_obj(const Mesh& mesh, const std::filesystem::path& path);  // atomic

void render_2d(const CompiledApproximation& f, const std::filesystem::path& figure, int resolution = 200);
void render_3d_picture(const Mesh& mesh, const Box& box, const std::filesystem::path& figure);

}  // namespace footlab::planners::approx
