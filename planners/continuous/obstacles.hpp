#pragma once
// What the continuous planner collides with: the floor's bounds, holes (floor polygons where no
// sole may stand) and 3D boxes resting on or above the floor, with yaw. Filled from a Scene of
// planners/scene (ENV.json) by scene_obstacles (scene_adapter.hpp); tests build it directly.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "geometry/vec2.hpp"

namespace footlab::planners::continuous {

using geometry::Vec2;
using geometry::cross;
using geometry::dot;
using geometry::norm;
using geometry::rotate;

struct ObstacleBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), size = Eigen::Vector3d::Zero();
  double yaw = 0;
  double bottom() const { return centre.z() - size.z() / 2; }
  double top() const { return centre.z() + size.z() / 2; }
};

struct Obstacles {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  std::vector<ObstacleBox> boxes;
  std::vector<std::vector<Vec2>> holes;
};

// A rectangle of the floor: centre, orientation and half extents along its own axes.
struct Rect {
  Vec2 centre;
  double yaw = 0, half_x = 0, half_y = 0;
  std::vector<Vec2> corners() const;  // counter-clockwise
};
// The same rectangle with its axes' directions computed once (u = (cos yaw, sin yaw), v = u
// turned by 90°): the validity checker tests thousands of them per planning query.
struct OrientedRect {
  Vec2 centre, u, v;
  double half_x = 0, half_y = 0;
  OrientedRect() = default;
  explicit OrientedRect(const Rect& r);
  OrientedRect(Vec2 centre, Vec2 u, double half_x, double half_y);
  std::array<Vec2, 4> corners() const;  // counter-clockwise
  double reach() const { return std::hypot(half_x, half_y); }  // half the diagonal
};
bool rects_overlap(const OrientedRect& a, const OrientedRect& b);  // separating axes; touching counts as overlap
bool rect_meets_polygon(const OrientedRect& r, const std::vector<Vec2>& polygon);  // simple polygon, closed sets
bool rect_inside_bounds(const OrientedRect& r, const Obstacles& o);
inline bool rects_overlap(const Rect& a, const Rect& b) { return rects_overlap(OrientedRect(a), OrientedRect(b)); }
inline bool rect_meets_polygon(const Rect& r, const std::vector<Vec2>& polygon) { return rect_meets_polygon(OrientedRect(r), polygon); }
inline bool rect_inside_bounds(const Rect& r, const Obstacles& o) { return rect_inside_bounds(OrientedRect(r), o); }
Rect footprint(const ObstacleBox& box);

}  // namespace footlab::planners::continuous
