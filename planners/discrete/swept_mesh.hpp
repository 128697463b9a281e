#pragma once
// The zero-level surface V_z = 0 of a swept-volume approximation as a triangle mesh (Fig. 5.3;
// the meshes of the "PQP variant" of §5.4), by CGAL's implicit surface mesher (Boissonnat-Oudot
// restricted Delaunay refinement), and the PLY file of a mesh.
#include <filesystem>

#include "planners/approx/render.hpp"

namespace footlab::planners::discrete {

struct SweptVolume;

struct MeshOptions {
  double facet_size = 0.025;      // m: radius bound of the surface Delaunay balls
  double facet_distance = 0.004;  // m: centre-to-surface distance bound
  double facet_angle_deg = 25;    // lower bound on the triangles' angles
  double seed_spacing = 0.04;     // m: grid on which sign changes seed every component
};

// Triangles oriented with V_z increasing along their normals (outward), in the left frame.
approx::Mesh mesh_zero_level(const SweptVolume& volume, const MeshOptions& options = {});

// ASCII PLY (vertices and triangular faces), written atomically.
void write_ply(const approx::Mesh& mesh, const std::filesystem::path& path);

}  // namespace footlab::planners::discrete
