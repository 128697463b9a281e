#include "planners/replanning/scenario.hpp"

#include <cmath>

#include "planners/discrete/simple_setup.hpp"
#include "support/error.hpp"

namespace footlab::planners::replanning {

const char* to_string(Event::Kind kind) {
  switch (kind) {
    case Event::Kind::move_box: return "move_box";
    case Event::Kind::remove_box: return "remove_box";
    case Event::Kind::add_box: return "add_box";
    case Event::Kind::move_goal: return "move_goal";
  }
  return "?";
}

std::size_t Scenario::box_count() const {
  std::size_t n = scene.boxes.size();
  for (const Event& e : events) n += e.kind == Event::Kind::add_box;
  return n;
}

namespace {

double positive(const support::JsonField& f) {
  const double v = f.as_double();
  if (!(v > 0) || !std::isfinite(v)) f.fail("must be a positive number");
  return v;
}

RepairSettings settings_from_json(const support::JsonField& f) {
  f.expect_object();
  f.expect_keys({"name", "iterations", "improver", "improver_iterations", "improve_commit_s", "commit_s", "rejoin_radius", "rejoin_yaw_deg", "smooth_steps", "point_spacing"});
  RepairSettings s;
  if (auto name = f.find("name")) {
    s.planner = name->as_string();
    if (std::find(discrete::kPlannerNames.begin(), discrete::kPlannerNames.end(), s.planner) ==
        discrete::kPlannerNames.end())
      name->fail("unknown planner '" + s.planner + "' (rrt, rrt-global, astar, arastar)");
  }
  if (auto it = f.find("iterations")) {
    const std::int64_t n = it->as_int64();
    if (n <= 0) it->fail("must be positive");
    s.iterations = static_cast<std::uint64_t>(n);
  }
  if (auto name = f.find("improver")) {
    s.improver = name->as_string();
    if (std::find(discrete::kPlannerNames.begin(), discrete::kPlannerNames.end(), s.improver) ==
        discrete::kPlannerNames.end())
      name->fail("unknown planner '" + s.improver + "' (rrt, rrt-global, astar, arastar)");
  }
  if (auto it = f.find("improver_iterations")) {
    const std::int64_t n = it->as_int64();
    if (n <= 0) it->fail("must be positive");
    s.improver_iterations = static_cast<std::uint64_t>(n);
  }
  if (auto c = f.find("improve_commit_s")) s.improve_commit_s = positive(*c);
  if (auto c = f.find("commit_s")) s.commit_s = positive(*c);
  if (auto r = f.find("rejoin_radius")) s.rejoin_radius = positive(*r);
  if (auto y = f.find("rejoin_yaw_deg")) s.rejoin_yaw_deg = positive(*y);
  if (auto n = f.find("smooth_steps")) {
    const std::int64_t v = n->as_int64();
    if (v < 1) n->fail("must be at least 1");
    s.smooth_steps = static_cast<std::size_t>(v);
  }
  if (auto p = f.find("point_spacing")) s.point_spacing = positive(*p);
  return s;
}

}  // namespace

Scenario scenario_from_json(const support::Json& json, const std::string& where, const robot::Robot& robot) {
  const support::JsonField root(json, where);
  root.expect_object();
  // The ENV.json part is read by the scene's own parser (its key check then names any stray key).
  support::Json env = json;
  env.erase("events");
  env.erase("planner");
  Scenario out;
  out.scene = scene::scene_from_json(env, where, robot);
  if (auto p = root.find("planner")) out.settings = settings_from_json(*p);
  const support::JsonField events = root["events"];
  std::vector<bool> present(out.scene.boxes.size(), true);
  double last_t = 0;
  for (std::size_t i = 0, n = events.expect_array(); i < n; ++i) {
    const support::JsonField f = events[i];
    f.expect_object();
    f.expect_keys({"t", "box", "centre", "yaw_deg", "remove", "add_box", "goal"});
    Event e;
    e.t = f["t"].as_double();
    if (!std::isfinite(e.t) || e.t < 0) f["t"].fail("must be a finite time >= 0");
    if (e.t < last_t) f["t"].fail("events must be in time order");
    last_t = e.t;
    const int kinds = f.has("centre") + f.has("remove") + f.has("add_box") + f.has("goal");
    if (kinds != 1) f.fail("expected exactly one of \"centre\" (a box moved), \"remove\", \"add_box\", \"goal\"");
    auto box_number = [&] {
      const support::JsonField b = f["box"];
      const std::int64_t k = b.as_int64();
      if (k < 0 || static_cast<std::size_t>(k) >= present.size()) b.fail("no box " + std::to_string(k));
      if (!present[k]) b.fail("box " + std::to_string(k) + " was removed");
      return static_cast<std::size_t>(k);
    };
    auto forbid = [&](std::initializer_list<const char*> keys) {
      for (const char* key : keys)
        if (f.has(key)) f[key].fail("not a field of this kind of event");
    };
    if (f.has("centre")) {
      e.kind = Event::Kind::move_box;
      e.box = box_number();
      const support::JsonField c = f["centre"];
      if (c.expect_array() != 3) c.fail("expected 3 numbers");
      const World before = world_after(out, out.events.size());
      e.new_box = *before.boxes[e.box];
      e.new_box.centre = {c[0].as_double(), c[1].as_double(), c[2].as_double()};
      if (auto yaw = f.find("yaw_deg")) e.new_box.yaw_deg = yaw->as_double();
    } else if (f.has("remove")) {
      e.kind = Event::Kind::remove_box;
      if (!f["remove"].as_bool()) f["remove"].fail("must be true");
      forbid({"yaw_deg"});
      e.box = box_number();
      present[e.box] = false;
    } else if (f.has("add_box")) {
      e.kind = Event::Kind::add_box;
      forbid({"box", "yaw_deg"});
      e.new_box = scene::box_from_json(f["add_box"]);
      e.box = present.size();
      present.push_back(true);
    } else {
      e.kind = Event::Kind::move_goal;
      forbid({"box", "yaw_deg"});
      const support::JsonField g = f["goal"];
      e.goal = scene::goal_from_json(g);
      if (!(e.goal.radius > 0)) g["radius"].fail("must be positive");
      if (!out.scene.bounds.contains(e.goal.x, e.goal.y)) g.fail("outside the bounds");
    }
    out.events.push_back(e);
  }
  return out;
}

Scenario read_scenario(const std::filesystem::path& path, const robot::Robot& robot) {
  return scenario_from_json(support::read_json_file(path), path.string(), robot);
}

support::Json scenario_to_json(const Scenario& scenario) {
  support::Json doc = scene::scene_to_json(scenario.scene);
  support::Json events = support::Json::array();
  for (const Event& e : scenario.events) {
    support::Json j{{"t", e.t}};
    const scene::Box& b = e.new_box;
    switch (e.kind) {
      case Event::Kind::move_box:
        j["box"] = e.box, j["centre"] = {b.centre.x(), b.centre.y(), b.centre.z()}, j["yaw_deg"] = b.yaw_deg;
        break;
      case Event::Kind::remove_box: j["box"] = e.box, j["remove"] = true; break;
      case Event::Kind::add_box:
        j["add_box"] = {{"centre", {b.centre.x(), b.centre.y(), b.centre.z()}},
                        {"size", {b.size.x(), b.size.y(), b.size.z()}},
                        {"yaw_deg", b.yaw_deg}};
        break;
      case Event::Kind::move_goal: j["goal"] = {{"x", e.goal.x}, {"y", e.goal.y}, {"radius", e.goal.radius}}; break;
    }
    events.push_back(j);
  }
  doc["events"] = events;
  const RepairSettings& s = scenario.settings;
  doc["planner"] = {{"name", s.planner},         {"iterations", s.iterations},
                    {"improver", s.improver},    {"improver_iterations", s.improver_iterations},
                    {"improve_commit_s", s.improve_commit_s},
                    {"commit_s", s.commit_s},    {"rejoin_radius", s.rejoin_radius},
                    {"rejoin_yaw_deg", s.rejoin_yaw_deg}, {"smooth_steps", s.smooth_steps},
                    {"point_spacing", s.point_spacing}};
  return doc;
}

World world_after(const Scenario& scenario, std::size_t applied) {
  World w;
  for (const scene::Box& b : scenario.scene.boxes) w.boxes.emplace_back(b);
  w.goal = scenario.scene.goal;
  for (std::size_t i = 0; i < applied && i < scenario.events.size(); ++i) {
    const Event& e = scenario.events[i];
    switch (e.kind) {
      case Event::Kind::move_box: w.boxes[e.box] = e.new_box; break;
      case Event::Kind::remove_box: w.boxes[e.box].reset(); break;
      case Event::Kind::add_box: w.boxes.emplace_back(e.new_box); break;
      case Event::Kind::move_goal: w.goal = e.goal; break;
    }
  }
  return w;
}

scene::Scene scene_of(const Scenario& scenario, const World& world) {
  scene::Scene s = scenario.scene;
  s.boxes.clear();
  for (const auto& b : world.boxes)
    if (b) s.boxes.push_back(*b);
  s.goal = world.goal;
  return s;
}

}  // namespace footlab::planners::replanning
