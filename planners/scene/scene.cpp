#include "planners/scene/scene.hpp"

#include <cmath>
#include <numbers>

#include "geometry/exact_kernel.hpp"
#include "geometry/exact_predicates.hpp"
#include "planners/scene/box_collision.hpp"
#include "support/error.hpp"

namespace footlab::planners::scene {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

double wrap_degrees(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180) a -= 360;
  if (a <= -180) a += 360;
  return a;
}

std::vector<double> numbers(const support::JsonField& f, std::size_t count) {
  if (f.expect_array() != count) f.fail("expected " + std::to_string(count) + " numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(f[i].as_double());
  return v;
}

std::vector<geometry::RationalPoint> exact_vertices(const Hole& hole) {
  std::vector<geometry::RationalPoint> out;
  for (const auto& p : hole.vertices) out.push_back(geometry::exact(geometry::Vec2{p.x(), p.y()}));
  return out;
}

// Twice the signed area, exactly: the sign orients the polygon.
int orientation_of(const std::vector<geometry::RationalPoint>& p) {
  geometry::Rational a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += u.x * v.y - u.y * v.x;
  }
  return sgn(a);
}

}  // namespace

Footprint successor(const Footprint& support, const Step& step) {
  const double c = std::cos(support.theta_deg * kDeg), s = std::sin(support.theta_deg * kDeg);
  return {robot::other(support.foot), support.x + step.x * c - step.y * s, support.y + step.x * s + step.y * c,
          wrap_degrees(support.theta_deg + step.theta_deg)};
}

Step step_between(const Footprint& support, const Footprint& landing) {
  const double c = std::cos(support.theta_deg * kDeg), s = std::sin(support.theta_deg * kDeg);
  const double dx = landing.x - support.x, dy = landing.y - support.y;
  return {dx * c + dy * s, -dx * s + dy * c, wrap_degrees(landing.theta_deg - support.theta_deg)};
}

std::array<Eigen::Vector2d, 4> Box::outline() const {
  const double yaw = yaw_deg * kDeg;
  const Eigen::Vector2d u{std::cos(yaw), std::sin(yaw)}, v{-u.y(), u.x()};
  const Eigen::Vector2d c = centre.head<2>();
  const double hx = size.x() / 2, hy = size.y() / 2;
  return {c - hx * u - hy * v, c + hx * u - hy * v, c + hx * u + hy * v, c - hx * u + hy * v};
}

bool Scene::reaches_goal(double x, double y) const {
  return (x - goal.x) * (x - goal.x) + (y - goal.y) * (y - goal.y) <= goal.radius * goal.radius;
}

Side parse_side(const support::JsonField& field) {
  const std::string s = field.as_string();
  if (s == "left") return Side::left;
  if (s == "right") return Side::right;
  field.fail("expected \"left\" or \"right\", got \"" + s + "\"");
}

Box box_from_json(const support::JsonField& f) {
  f.expect_object();
  f.expect_keys({"centre", "size", "yaw_deg"});
  Box box;
  const std::vector<double> c = numbers(f["centre"], 3), s = numbers(f["size"], 3);
  box.centre = {c[0], c[1], c[2]};
  box.size = {s[0], s[1], s[2]};
  for (int k = 0; k < 3; ++k)
    if (!(s[k] > 0)) f["size"][k].fail("a box size must be positive");
  if (auto yaw = f.find("yaw_deg")) box.yaw_deg = yaw->as_double();
  return box;
}

Goal goal_from_json(const support::JsonField& goal) {
  goal.expect_object();
  goal.expect_keys({"x", "y", "radius"});
  return {goal["x"].as_double(), goal["y"].as_double(), goal["radius"].as_double()};
}

Scene scene_from_json(const support::Json& json, const std::string& where, const robot::Robot& robot) {
  support::JsonField root(json, where);
  root.expect_object();
  root.expect_keys({"name", "bounds", "holes", "boxes", "start", "goal"});
  Scene scene;
  if (auto name = root.find("name")) scene.name = name->as_string();
  const std::vector<double> b = numbers(root["bounds"], 4);
  scene.bounds = {b[0], b[1], b[2], b[3]};
  if (!(b[0] < b[1])) root["bounds"].fail("xmin must be less than xmax");
  if (!(b[2] < b[3])) root["bounds"].fail("ymin must be less than ymax");
  if (auto holes = root.find("holes")) {
    for (std::size_t i = 0, n = holes->expect_array(); i < n; ++i) {
      const support::JsonField h = (*holes)[i];
      const std::size_t m = h.expect_array();
      if (m < 3) h.fail("a hole needs at least 3 vertices");
      Hole hole;
      for (std::size_t k = 0; k < m; ++k) {
        const std::vector<double> p = numbers(h[k], 2);
        hole.vertices.emplace_back(p[0], p[1]);
      }
      const auto exact = exact_vertices(hole);
      if (auto why = geometry::why_not_simple(exact)) h.fail("not a simple polygon: " + *why);
      if (orientation_of(exact) < 0) std::reverse(hole.vertices.begin(), hole.vertices.end());
      scene.holes.push_back(std::move(hole));
    }
  }
  if (auto boxes = root.find("boxes")) {
    for (std::size_t i = 0, n = boxes->expect_array(); i < n; ++i) {
      scene.boxes.push_back(box_from_json((*boxes)[i]));
    }
  }
  const support::JsonField start = root["start"];
  start.expect_object();
  start.expect_keys({"support", "x", "y", "theta_deg"});
  scene.start = {parse_side(start["support"]), start["x"].as_double(), start["y"].as_double(),
                 start["theta_deg"].as_double()};
  scene.goal = goal_from_json(root["goal"]);
  validate_scene(scene, where, robot);
  return scene;
}

void validate_scene(const Scene& scene, const std::string& where, const robot::Robot& robot) {
  const Bounds& b = scene.bounds;
  if (!(b.xmin < b.xmax && b.ymin < b.ymax)) throw InputError(where + ": bounds", "empty floor");
  for (std::size_t i = 0; i < scene.holes.size(); ++i) {
    const std::string at = where + ": holes[" + std::to_string(i) + "]";
    if (scene.holes[i].vertices.size() < 3) throw InputError(at, "a hole needs at least 3 vertices");
    if (auto why = geometry::why_not_simple(exact_vertices(scene.holes[i])))
      throw InputError(at, "not a simple polygon: " + *why);
  }
  for (std::size_t i = 0; i < scene.boxes.size(); ++i)
    if (!(scene.boxes[i].size.minCoeff() > 0))
      throw InputError(where + ": boxes[" + std::to_string(i) + "].size", "a box size must be positive");
  const auto sole = sole_outline(robot, scene.start);
  if (!sole_inside_bounds(scene, sole)) throw InputError(where + ": start", "the support sole leaves the bounds");
  if (sole_meets_holes(scene, sole)) throw InputError(where + ": start", "the support sole meets a hole");
  if (RobotBoxCollision(robot, scene).collides(standing_frames(robot, scene.start)))
    throw InputError(where + ": start", "the robot standing there in the via-point posture meets a box");
  if (!(scene.goal.radius > 0)) throw InputError(where + ": goal.radius", "must be positive");
  if (!b.contains(scene.goal.x, scene.goal.y)) throw InputError(where + ": goal", "outside the bounds");
}

std::filesystem::path example_path(const std::string& name) {
  return std::filesystem::path(FOOTLAB_EXAMPLES_DIR) / name;
}

Scene read_scene(const std::filesystem::path& path, const robot::Robot& robot) {
  return scene_from_json(support::read_json_file(path), path.string(), robot);
}

support::Json scene_to_json(const Scene& scene) {
  support::Json holes = support::Json::array(), boxes = support::Json::array();
  for (const Hole& h : scene.holes) {
    support::Json vs = support::Json::array();
    for (const auto& p : h.vertices) vs.push_back({p.x(), p.y()});
    holes.push_back(vs);
  }
  for (const Box& b : scene.boxes)
    boxes.push_back({{"centre", {b.centre.x(), b.centre.y(), b.centre.z()}},
                     {"size", {b.size.x(), b.size.y(), b.size.z()}},
                     {"yaw_deg", b.yaw_deg}});
  return {{"name", scene.name},
          {"bounds", {scene.bounds.xmin, scene.bounds.xmax, scene.bounds.ymin, scene.bounds.ymax}},
          {"holes", holes},
          {"boxes", boxes},
          {"start", {{"support", robot::to_string(scene.start.foot)}, {"x", scene.start.x}, {"y", scene.start.y},
                     {"theta_deg", scene.start.theta_deg}}},
          {"goal", {{"x", scene.goal.x}, {"y", scene.goal.y}, {"radius", scene.goal.radius}}}};
}

}  // namespace footlab::planners::scene
