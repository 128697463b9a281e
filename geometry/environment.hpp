#pragma once
// Planar environments of §6.1: a start, a goal and pairwise disjoint simple polygonal
// obstacles (closed sets: the boundary is collision). Coordinates are exact rationals; a
// double copy serves the floating-point searches. Format: docs/formats-geometry.md.
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/rational.hpp"
#include "geometry/vec2.hpp"
#include "support/json.hpp"

namespace footlab::geometry {

struct Polygon {
  std::vector<RationalPoint> exact;  // counter-clockwise after validation
  std::vector<Vec2> vertices;        // the same, rounded to doubles
  Vec2 lo, hi;                       // bounding box of `vertices`
};

struct Environment {
  RationalPoint start, goal;
  std::vector<Polygon> polygons;
  Vec2 start_d() const { return {to_double(start.x), to_double(start.y)}; }
  Vec2 goal_d() const { return {to_double(goal.x), to_double(goal.y)}; }
};

// Builds a polygon from exact vertices, orienting it counter-clockwise.
Polygon make_polygon(std::vector<RationalPoint> vertices);

// Reads and validates {"start", "goal", "polygons"}; InputError names the file and field:
// fewer than 3 vertices, repeated vertices, a polygon that is not simple, two polygons that
// touch or overlap, a start or goal inside or on an obstacle.
Environment environment_from_json(const support::Json& json, const std::string& where);
Environment read_environment(const std::filesystem::path& path);
// Validation alone (used by generators too); `where` prefixes the field names.
void validate_environment(const Environment& env, const std::string& where);

support::Json environment_to_json(const Environment& env);  // coordinates as exact strings
support::Json point_json(Vec2 p);
support::Json point_json(const RationalPoint& p);

}  // namespace footlab::geometry
