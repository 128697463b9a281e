#pragma once
// Scenes of the footstep planners (ENV.json, docs/formats-scene.md): a rectangular floor, holes
// in it where no sole may be placed (the 2D obstacles of §5.3), 3D boxes (obstacles on the floor,
// or bars and cables above it to step over, Fig. 5.8), the start (the support foot's world pose,
// the robot standing in the via-point posture Q_support) and a goal disk for a support foot's
// centre. One format for every planner of footlab, so that they are compared on the same scenes.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/robot/robot_model.hpp"
#include "support/json.hpp"

namespace footlab::planners::scene {

using robot::Side;

// A foot on the floor: which foot, its sole centre and its yaw (degrees, as in the files).
struct Footprint {
  Side foot = Side::left;
  double x = 0, y = 0, theta_deg = 0;
};

// A step [x, y, theta_deg] (or [x, y, theta_deg, swing_height]) of STEPS.json: the landing foot
// in the support foot's frame, and the via-point height of the swing that lands it (§4.2.1's
// SF_z(T); 0: the gait's via_z).
struct Step {
  double x = 0, y = 0, theta_deg = 0;
  double swing_height = 0;
};

// delta of §5.2: the footprint reached from `support` by `step`, i.e. the other foot at
// (x + x' cos(theta) - y' sin(theta), y + x' sin(theta) + y' cos(theta), theta + theta').
// The thesis prints the rotation without the translation (x, y) of the support foot, an evident
// typo (the successor of a state would not depend on where that state is).
Footprint successor(const Footprint& support, const Step& step);
// The step that leads from `support` to `landing` (the inverse of successor, angle wrapped to
// (-180, 180]).
Step step_between(const Footprint& support, const Footprint& landing);

struct Bounds {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  bool contains(double x, double y) const { return x >= xmin && x <= xmax && y >= ymin && y <= ymax; }
};

// A hole: a simple polygon of the floor (counter-clockwise after reading).
struct Hole {
  std::vector<Eigen::Vector2d> vertices;
};

// A box: centre (x, y, z), size (lx, ly, lz) along its own axes, yaw about the vertical.
struct Box {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), size = Eigen::Vector3d::Ones();
  double yaw_deg = 0;
  double bottom() const { return centre.z() - size.z() / 2; }
  double top() const { return centre.z() + size.z() / 2; }
  // The four corners of its outline seen from above, counter-clockwise.
  std::array<Eigen::Vector2d, 4> outline() const;
};

struct Goal {
  double x = 0, y = 0, radius = 0;
};

struct Scene {
  std::string name;
  Bounds bounds;
  std::vector<Hole> holes;
  std::vector<Box> boxes;
  Footprint start;  // the support foot; start.foot is the first support
  Goal goal;
  // Does a support foot whose centre is at (x, y) reach the goal? (distance <= radius)
  bool reaches_goal(double x, double y) const;
};

// The sole of `foot` on the floor: the robot's foot_length x foot_width rectangle about the
// sole centre, counter-clockwise.
std::array<Eigen::Vector2d, 4> sole_outline(const robot::Robot& robot, const Footprint& foot);

// Exact tests on the doubles given (orientation predicates filtered in floating point and
// decided with GMP rationals when the filter cannot): the closed sole meets a closed hole; the
// sole lies inside the floor's bounds.
bool sole_meets_holes(const Scene& scene, const std::array<Eigen::Vector2d, 4>& sole);
bool sole_inside_bounds(const Scene& scene, const std::array<Eigen::Vector2d, 4>& sole);
// The foot's collision box seen from above (robot.foot_box, centred where the robot file puts it
// in the sole frame), each side pushed out by `margin`.
std::array<Eigen::Vector2d, 4> foot_outline(const robot::Robot& robot, const Footprint& foot, double margin);
// Exactly (the same predicates): that outline meets the outline of a box that comes lower than
// the top of the foot box plus `margin` (a foot standing there would touch the box).
bool foot_meets_boxes(const Scene& scene, const robot::Robot& robot, const Footprint& foot, double margin);
// Both tests: the foot may stand there.
bool sole_free(const Scene& scene, const robot::Robot& robot, const Footprint& foot);
// The scene with every box grown by `margin` on every side (what a body must clear to stay
// `margin` away from the boxes).
Scene grow_boxes(Scene scene, double margin);

// Reads and validates ENV.json (InputError naming the file and field): unknown keys, bounds
// that are empty, holes with fewer than 3 vertices or not simple, boxes with a non-positive
// size, a start sole outside the bounds or meeting a hole, a robot standing at the start in the
// via-point posture that meets a box, a goal outside the bounds or with a non-positive radius.
Scene read_scene(const std::filesystem::path& path, const robot::Robot& robot = robot::default_robot());
Scene scene_from_json(const support::Json& json, const std::string& where,
                      const robot::Robot& robot = robot::default_robot());
// The checks of read_scene on a scene built in code (`where` names it in the errors).
void validate_scene(const Scene& scene, const std::string& where, const robot::Robot& robot = robot::default_robot());
support::Json scene_to_json(const Scene& scene);

Side parse_side(const support::JsonField& field);  // "left" or "right"
// One box {"centre", "size", "yaw_deg"} and one goal {"x", "y", "radius"} of ENV.json (the
// fields' own checks; the scene's checks are validate_scene's).
Box box_from_json(const support::JsonField& field);
Goal goal_from_json(const support::JsonField& field);

// examples/<name> of the source tree (the reconstructed setups that claims and benchmarks use).
std::filesystem::path example_path(const std::string& name);

}  // namespace footlab::planners::scene
