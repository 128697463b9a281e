// The only translation unit that includes CGAL's surface mesher (it is heavy to compile).
#include "planners/discrete/swept_mesh.hpp"

#include <mutex>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>

#include "planners/discrete/swept_volume.hpp"
#include "support/files.hpp"

namespace footlab::planners::discrete {

namespace {

using Triangulation = CGAL::Surface_mesh_default_triangulation_3;
using Complex = CGAL::Complex_2_in_triangulation_3<Triangulation>;
using Traits = Triangulation::Geom_traits;
using Point = Traits::Point_3;
using Function = std::function<Traits::FT(Point)>;
using Surface = CGAL::Implicit_surface_3<Traits, Function>;

}  // namespace

approx::Mesh mesh_zero_level(const SweptVolume& volume, const MeshOptions& options) {
  auto V = [&](const Eigen::Vector3d& p) { return volume.value(p); };
  // Seeds: a point of the zero level (by bisection) on every edge of a grid over the box whose
  // ends have opposite signs. The mesher starts from them, so that no component of the volume
  // (the legs may sweep disjoint volumes) is missed, as random rays from one centre could.
  const Box3& B = volume.box;
  const Eigen::Vector3d size = B.hi - B.lo;
  std::array<int, 3> n{};
  for (int k = 0; k < 3; ++k) n[k] = std::max(2, static_cast<int>(std::ceil(size[k] / options.seed_spacing)) + 1);
  auto grid_point = [&](int i, int j, int k) {
    return Eigen::Vector3d(B.lo.x() + size.x() * i / (n[0] - 1), B.lo.y() + size.y() * j / (n[1] - 1),
                           B.lo.z() + size.z() * k / (n[2] - 1));
  };
  std::vector<double> value(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
  auto at = [&](int i, int j, int k) -> double& { return value[(static_cast<std::size_t>(k) * n[1] + j) * n[0] + i]; };
  Eigen::Vector3d centre = B.lo;
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        at(i, j, k) = V(grid_point(i, j, k));
        if (at(i, j, k) < lowest) lowest = at(i, j, k), centre = grid_point(i, j, k);
      }
  approx::Mesh mesh;
  if (!(lowest <= 0)) return mesh;  // no point of the grid inside: nothing to mesh
  std::vector<Point> seeds;
  auto bisect = [&](Eigen::Vector3d a, Eigen::Vector3d b) {  // V(a) <= 0 < V(b)
    for (int it = 0; it < 30; ++it) {
      const Eigen::Vector3d m = (a + b) / 2;
      (V(m) <= 0 ? a : b) = m;
    }
    const Eigen::Vector3d m = (a + b) / 2;
    seeds.emplace_back(m.x(), m.y(), m.z());
  };
  const int step[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& s : step) {
          const int i2 = i + s[0], j2 = j + s[1], k2 = k + s[2];
          if (i2 >= n[0] || j2 >= n[1] || k2 >= n[2]) continue;
          const double va = at(i, j, k), vb = at(i2, j2, k2);
          if ((va <= 0) == (vb <= 0)) continue;
          if (va <= 0) bisect(grid_point(i, j, k), grid_point(i2, j2, k2));
          else bisect(grid_point(i2, j2, k2), grid_point(i, j, k));
        }

  // One volume is meshed at a time: a build meshing two volumes at once on two threads ended
  // once in a heap corruption inside the mesher and once in one of its assertions, so CGAL's
  // surface mesher is not relied on to be safe across threads here.
  static std::mutex mesher;
  const std::lock_guard lock(mesher);
  Triangulation tr;
  tr.insert(seeds.begin(), seeds.end());
  Complex c2t3(tr);
  double radius2 = 0;  // a sphere around the grid's lowest point that holds the whole box
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? B.hi.x() : B.lo.x(), (c & 2) ? B.hi.y() : B.lo.y(), (c & 4) ? B.hi.z() : B.lo.z());
    radius2 = std::max(radius2, (corner - centre).squaredNorm());
  }
  radius2 *= 1.01;
  const Surface surface([&](Point p) { return V(Eigen::Vector3d(p.x(), p.y(), p.z())); },
                        Traits::Sphere_3(Point(centre.x(), centre.y(), centre.z()), radius2), 1e-5);
  const CGAL::Surface_mesh_default_criteria_3<Triangulation> criteria(options.facet_angle_deg, options.facet_size,
                                                                       options.facet_distance);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Non_manifold_tag(), 0);

  std::map<Triangulation::Vertex_handle, int> index;
  auto vertex = [&](Triangulation::Vertex_handle v) {
    auto [it, fresh] = index.emplace(v, static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back({v->point().x(), v->point().y(), v->point().z()});
    return it->second;
  };
  for (auto f = c2t3.facets_begin(); f != c2t3.facets_end(); ++f) {
    const auto cell = f->first;
    const int opposite = f->second;
    std::array<int, 3> t{vertex(cell->vertex((opposite + 1) & 3)), vertex(cell->vertex((opposite + 2) & 3)),
                         vertex(cell->vertex((opposite + 3) & 3))};
    // Outward: V grows along the normal (checked 2 mm on either side of the centroid).
    Eigen::Vector3d p[3];
    for (int c = 0; c < 3; ++c) p[c] = Eigen::Vector3d(mesh.vertices[t[c]][0], mesh.vertices[t[c]][1], mesh.vertices[t[c]][2]);
    const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
    if (normal.norm() > 0) {
      const Eigen::Vector3d g = (p[0] + p[1] + p[2]) / 3, u = 0.002 * normal.normalized();
      if (V(g + u) < V(g - u)) std::swap(t[1], t[2]);
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

void write_ply(const approx::Mesh& mesh, const std::filesystem::path& path) {
  std::ostringstream o;
  o.precision(9);
  o << "ply\nformat ascii 1.0\ncomment footlab swept volume zero level (metres, support foot frame)\n"
    << "element vertex " << mesh.vertices.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
    << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : mesh.vertices) o << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& t : mesh.triangles) o << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  support::write_file_atomic(path, o.str());
}

}  // namespace footlab::planners::discrete
