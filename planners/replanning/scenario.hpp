#pragma once
// SCENARIO.json (docs/formats-scene.md): a scene of ENV.json whose boxes and goal change while the
// robot walks (§5.4: "the goal and 3D obstacles can be moved in real-time"), with the events
// at their times of walking, and optionally the repair planner's settings.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "planners/scene/scene.hpp"

namespace footlab::planners::replanning {

// Boxes are numbered as in ENV.json's "boxes", then each added box takes the next number in the
// order of the events; a removed box keeps its number (it is just absent).
struct Event {
  enum class Kind { move_box, remove_box, add_box, move_goal };
  double t = 0;  // s of walking time from the start
  Kind kind = Kind::move_box;
  std::size_t box = 0;  // move_box, remove_box; for add_box the number it takes
  scene::Box new_box;   // move_box (its size kept), add_box
  scene::Goal goal;     // move_goal
};
const char* to_string(Event::Kind kind);

struct RepairSettings {
  std::string planner = "rrt";       // repairs: a planner of planners/discrete (kPlannerNames)
  std::uint64_t iterations = 20000;  // per repair query (RRT iterations or expansions): deterministic
  std::string improver = "arastar";  // the first plan, and improving the rest of the path when idle
  std::uint64_t improver_iterations = 600;  // expansions
  double improve_commit_s = 2.4;     // an improvement changes nothing before now + this
  double commit_s = 0.1;  // a repair keeps every half-step starting before now + commit_s
  double rejoin_radius = 0.05;       // m: a repair joins the old plan at a footprint this close
  double rejoin_yaw_deg = 7.5;       // and turned at most this much from it (the lattice cell)
  std::size_t smooth_steps = 2;      // steps resmoothed at once by a repair (the rest when idle)
  double point_spacing = 0.05;       // m, of the obstacle points (the planners' check)
};

struct Scenario {
  scene::Scene scene;  // at t = 0
  std::vector<Event> events;  // by time
  RepairSettings settings;
  std::size_t box_count() const;  // ENV boxes + added ones
};

// Reads and validates SCENARIO.json: the keys of ENV.json (read by scene::scene_from_json),
// "events" (times finite, >= 0 and non-decreasing; a box number names a box present at that
// time; exactly one of "centre", "remove", "add_box", "goal" per event) and "planner". InputError
// naming the file and field.
Scenario scenario_from_json(const support::Json& json, const std::string& where,
                            const robot::Robot& robot = robot::default_robot());
Scenario read_scenario(const std::filesystem::path& path, const robot::Robot& robot = robot::default_robot());
support::Json scenario_to_json(const Scenario& scenario);

// The world after the first `applied` events: boxes by number (absent: removed or not added yet).
struct World {
  std::vector<std::optional<scene::Box>> boxes;
  scene::Goal goal;
};
World world_after(const Scenario& scenario, std::size_t applied);
// The scene of `world` (the present boxes in number order, the world's goal; start as given).
scene::Scene scene_of(const Scenario& scenario, const World& world);

}  // namespace footlab::planners::replanning
