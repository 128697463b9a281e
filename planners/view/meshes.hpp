#pragma once
// Triangle meshes and polylines of the 3D view, in metres, z up: the collision shape of each link
// of the robot file (the FCL boxes and capsules of robot::link_geometry, placed in the link's
// frame by robot::link_geometry_offset) and the scene (the floor, its holes, the boxes shaded by
// height, a plan's soles, the CoM and ZMP traces). One description for the glTF file and the
// still image.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/robot/body.hpp"
#include "planners/scene/scene.hpp"
#include "planners/view/motion.hpp"

namespace footlab::planners::view {

struct Rgba {
  float r = 0.5f, g = 0.5f, b = 0.5f, a = 1.0f;
};

struct Mesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions, normals;
  std::vector<std::uint32_t> triangles;  // 3 indices per triangle
  Rgba color;
  void add(const Mesh& other);  // appends other's triangles (same colour)
};

struct Polyline {
  std::string name;
  std::vector<Eigen::Vector3f> points;
  Rgba color;
};

// A box of size `size` about the origin, and a capsule of the segment [-length/2, length/2] on z
// with `radius` (FCL's shapes), then moved by `pose`.
Mesh box_mesh(const Eigen::Vector3d& size, const robot::Pose& pose);
Mesh capsule_mesh(double radius, double length, const robot::Pose& pose, int segments = 20, int rings = 6);
// A flat polygon (simple, any orientation) at height z, facing up: CGAL's triangulation.
Mesh polygon_mesh(const std::vector<Eigen::Vector2d>& outline, double z);

// The collision shape of `link` in the link's frame.
Mesh link_mesh(const robot::Robot& robot, int link);

// Meshes shown only from time `from` to time `to` (boxes that move or appear while the robot walks).
struct TimedGroup {
  std::string name;
  double from = 0, to = 0;
  std::vector<Mesh> meshes;
  bool shown_at(double t) const { return t >= from && t < to; }
};

// What the scene shows besides the robot.
struct SceneModel {
  std::vector<Mesh> meshes;
  std::vector<Polyline> lines;
  std::vector<TimedGroup> timed;
};
// A scene as it is from a time on: its boxes are shown from `from` to the next one's `from`.
struct SceneEpoch {
  double from = 0;
  scene::Scene scene;
};
// The floor and holes and boxes of `scene` (when given), the soles of `footprints` (a plan's), and
// the CoM and ZMP traces of `motion`. With `epochs`, the boxes are theirs (timed), not the scene's.
SceneModel scene_model(const robot::Robot& robot, const scene::Scene* scene, const std::vector<scene::Footprint>& footprints,
                       const Motion& motion, const std::vector<SceneEpoch>& epochs = {});

}  // namespace footlab::planners::view
