#include "planners/view/meshes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>

#include "planners/robot/link_geometry.hpp"
#include "planners/scene/render.hpp"
#include "support/error.hpp"

namespace footlab::planners::view {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Eigen::Vector3f f3(const Eigen::Vector3d& v) { return v.cast<float>(); }

void add_vertex(Mesh& m, const robot::Pose& pose, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  m.positions.push_back(f3(pose.apply(p)));
  m.normals.push_back(f3(pose.R * n));
}

Rgba rgba(const support::Color& c) {
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), static_cast<float>(c.a)};
}

// The sole of a plan's footprint, a thin plate on the floor: left blue, right red (as PLAN.svg).
Mesh sole_mesh(const robot::Robot& robot, const scene::Footprint& f, std::size_t k) {
  const auto corners = scene::sole_outline(robot, f);
  Mesh m = polygon_mesh({corners.begin(), corners.end()}, 0.002);
  m.name = "footprint " + std::to_string(k) + " (" + robot::to_string(f.foot) + ")";
  m.color = f.foot == Side::left ? Rgba{0.10f, 0.35f, 0.85f, 0.6f} : Rgba{0.85f, 0.20f, 0.15f, 0.6f};
  return m;
}

double tallest_box(const std::vector<const scene::Scene*>& scenes) {
  double tallest = 0;
  for (const scene::Scene* s : scenes)
    for (const scene::Box& box : s->boxes) tallest = std::max(tallest, box.top());
  return tallest;
}

// The boxes of a scene, shaded by height as in ENV.svg (scene::box_fill).
std::vector<Mesh> box_meshes(const scene::Scene& scene, double tallest) {
  std::vector<Mesh> out;
  for (std::size_t k = 0; k < scene.boxes.size(); ++k) {
    const scene::Box& box = scene.boxes[k];
    Mesh m = box_mesh(box.size, robot::yaw_pose(box.centre.x(), box.centre.y(), box.centre.z(),
                                                box.yaw_deg * std::numbers::pi / 180));
    m.name = "box " + std::to_string(k);
    m.color = rgba(scene::box_fill(box, tallest));
    out.push_back(m);
  }
  return out;
}

}  // namespace

void Mesh::add(const Mesh& other) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (std::uint32_t i : other.triangles) triangles.push_back(base + i);
}

Mesh box_mesh(const Eigen::Vector3d& size, const robot::Pose& pose) {
  Mesh m;
  const Eigen::Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, n) right-handed
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis], p[u] = a * h[u], p[v] = b * h[v];
        add_vertex(m, pose, p, n);
      }
      // Counter-clockwise seen from outside: (0, 1, 2) when sign > 0, reversed otherwise.
      const std::array<std::uint32_t, 6> quad = sign > 0 ? std::array<std::uint32_t, 6>{0, 1, 2, 0, 2, 3}
                                                         : std::array<std::uint32_t, 6>{0, 2, 1, 0, 3, 2};
      for (std::uint32_t i : quad) m.triangles.push_back(base + i);
    }
  return m;
}

Mesh capsule_mesh(double radius, double length, const robot::Pose& pose, int segments, int rings) {
  Mesh m;
  // Rows of vertices from the bottom pole to the top pole: `rings` rows on each hemisphere (their
  // centres at z = -+length/2), the two equators joined by the cylinder.
  std::vector<std::pair<double, double>> rows;  // (polar angle from -z, centre z)
  for (int i = 0; i <= rings; ++i) rows.push_back({std::numbers::pi / 2 * i / rings, -length / 2});
  for (int i = 0; i <= rings; ++i) rows.push_back({std::numbers::pi / 2 * (1 + static_cast<double>(i) / rings), length / 2});
  for (const auto& [polar, centre] : rows)
    for (int j = 0; j <= segments; ++j) {
      const double a = 2 * std::numbers::pi * j / segments;
      const Eigen::Vector3d n(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar));
      add_vertex(m, pose, Eigen::Vector3d(0, 0, centre) + radius * n, n);
    }
  const auto width = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t r = 0; r + 1 < rows.size(); ++r)
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j) {
      const std::uint32_t a = r * width + j, b = a + 1, c = a + width, d = c + 1;
      for (std::uint32_t i : {a, b, d, a, d, c}) m.triangles.push_back(i);
    }
  return m;
}

Mesh polygon_mesh(const std::vector<Eigen::Vector2d>& outline, double z) {
  CGAL::Polygon_2<Kernel> polygon;
  for (const auto& p : outline) polygon.push_back({p.x(), p.y()});
  if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
  std::vector<CGAL::Polygon_2<Kernel>> triangles;
  CGAL::Polygon_triangulation_decomposition_2<Kernel>()(polygon, std::back_inserter(triangles));
  Mesh m;
  for (const auto& tri : triangles) {
    ensure(tri.size() == 3, "polygon_mesh: the decomposition gave a piece that is not a triangle");
    const bool ccw = tri.is_counterclockwise_oriented();
    for (int k = 0; k < 3; ++k) {
      const auto& v = tri[ccw ? k : 2 - k];
      m.triangles.push_back(static_cast<std::uint32_t>(m.positions.size()));
      add_vertex(m, {}, {v.x(), v.y(), z}, {0, 0, 1});
    }
  }
  return m;
}

Mesh link_mesh(const robot::Robot& robot, int link) {
  const auto geometry = robot::link_geometry(robot, link);
  const robot::Pose offset = robot::link_geometry_offset(robot, link);
  Mesh m;
  if (const auto* box = dynamic_cast<const fcl::Boxd*>(geometry.get())) {
    m = box_mesh(box->side, offset);
  } else if (const auto* capsule = dynamic_cast<const fcl::Capsuled*>(geometry.get())) {
    m = capsule_mesh(capsule->radius, capsule->lz, offset);
  } else {
    throw InternalError(std::string("link_mesh: ") + robot::link_name(link) + " is neither a box nor a capsule");
  }
  m.name = robot::link_name(link);
  const bool left = link == robot::left_thigh || link == robot::left_shin || link == robot::left_foot;
  const bool right = link == robot::right_thigh || link == robot::right_shin || link == robot::right_foot;
  m.color = left ? Rgba{0.35f, 0.55f, 0.90f, 1} : right ? Rgba{0.90f, 0.45f, 0.40f, 1} : Rgba{0.75f, 0.75f, 0.78f, 1};
  return m;
}

SceneModel scene_model(const robot::Robot& robot, const scene::Scene* scene, const std::vector<scene::Footprint>& footprints,
                       const Motion& motion, const std::vector<SceneEpoch>& epochs) {
  SceneModel s;
  if (scene) {
    const scene::Bounds& b = scene->bounds;
    Mesh floor = polygon_mesh({{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}}, 0);
    floor.name = "floor";
    floor.color = {0.93f, 0.92f, 0.88f, 1};
    s.meshes.push_back(floor);
    for (std::size_t k = 0; k < scene->holes.size(); ++k) {
      Mesh hole = polygon_mesh(scene->holes[k].vertices, 0.001);
      hole.name = "hole " + std::to_string(k);
      hole.color = {0.22f, 0.22f, 0.22f, 1};
      s.meshes.push_back(hole);
    }
    if (epochs.empty())
      for (Mesh& m : box_meshes(*scene, tallest_box({scene}))) s.meshes.push_back(std::move(m));
  }
  std::vector<const scene::Scene*> scenes;
  for (const SceneEpoch& e : epochs) scenes.push_back(&e.scene);
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "boxes from %.2f s", epochs[k].from);
    const double to = k + 1 < epochs.size() ? epochs[k + 1].from : std::numeric_limits<double>::infinity();
    s.timed.push_back({name, epochs[k].from, to, box_meshes(epochs[k].scene, tallest_box(scenes))});
  }
  for (std::size_t k = 0; k < footprints.size(); ++k) s.meshes.push_back(sole_mesh(robot, footprints[k], k));
  Polyline com{"CoM", {}, {0.10f, 0.60f, 0.20f, 1}}, zmp{"ZMP", {}, {0.80f, 0.45f, 0.05f, 1}};
  for (std::size_t i = 0; i < motion.size(); ++i) {
    com.points.push_back(f3(motion.world_point(motion.com[i])));
    zmp.points.push_back(f3(motion.world_point({motion.zmp[i].x(), motion.zmp[i].y(), 0.003})));
  }
  s.lines = {com, zmp};
  return s;
}

}  // namespace footlab::planners::view
