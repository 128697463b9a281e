#include "planners/replanning/random_scenarios.hpp"

#include <cmath>
#include <numbers>

#include "planners/replanning/replanner.hpp"
#include "support/rng.hpp"

namespace footlab::planners::replanning {

namespace {

scene::Box random_box(support::Rng& rng, double x, double y, double path_yaw_deg) {
  scene::Box b;
  if (rng.coin(0.5)) {  // a bar 5 cm above the floor, across the path
    const double length = rng.uniform(0.6, 1.0);
    b.size = {0.08, length, 0.08};
    b.centre = {x, y, 0.05 + 0.04};
    b.yaw_deg = path_yaw_deg + rng.uniform(-20, 20);
  } else {  // a block on the floor
    const double h = rng.uniform(0.1, 0.3);
    b.size = {rng.uniform(0.15, 0.35), rng.uniform(0.15, 0.35), h};
    b.centre = {x, y, h / 2};
    b.yaw_deg = rng.uniform(0, 90);
  }
  return b;
}

}  // namespace

Scenario random_scenario(const discrete::SimpleSetup& base, std::uint64_t seed) {
  support::Rng rng(support::derive_seed(seed, 1));
  Scenario s;
  s.scene.name = "random " + std::to_string(seed);
  s.scene.bounds = {0, 4, -1.2, 1.2};
  s.scene.start = {robot::Side::left, 0.4, 0, 0};
  s.scene.goal = {3.6, 0, 0.2};
  // At the sides: a bar 5 cm above the floor along the corridor, and a block on the floor.
  scene::Box bar;
  bar.size = {0.08, rng.uniform(0.6, 1.0), 0.08};
  bar.centre = {rng.uniform(1.2, 2.8), -1.0, 0.05 + 0.04};
  bar.yaw_deg = 90;
  scene::Box block;
  block.size = {rng.uniform(0.2, 0.4), rng.uniform(0.15, 0.3), rng.uniform(0.1, 0.3)};
  block.centre = {rng.uniform(1.2, 2.8), 1.0, block.size.z() / 2};
  s.scene.boxes = {bar, block};
  Replanner planner(base, s.settings, seed);
  Work work;
  const auto first = planner.initial(s.scene, work);
  if (!first) return s;  // no event: the run reports no plan
  const double horizon = first->duration();
  double t = rng.uniform(1.0, 0.3 * horizon);
  for (int e = 0; e < 2; ++e) {
    // On the path, 0.6 to 0.9 m (two steps or more) ahead of where the current step lands: on
    // the first footprint that far, across the direction from that landing to it.
    const std::size_t landing = first->step_at(t) + 1;
    if (landing >= first->footprints.size()) break;
    const scene::Footprint& from = first->footprints[landing];
    const double ahead = rng.uniform(0.6, 0.9);
    std::size_t j = landing + 1;
    while (j < first->footprints.size() && std::hypot(first->footprints[j].x - from.x, first->footprints[j].y - from.y) < ahead) ++j;
    if (j >= first->footprints.size()) break;
    const scene::Footprint& at = first->footprints[j];
    const double yaw = std::atan2(at.y - from.y, at.x - from.x) * 180 / std::numbers::pi;
    Event ev;
    ev.t = t;
    const double x = at.x, y = at.y;
    const std::size_t moved = e == 0 ? rng.below(2) : 1 - s.events[0].box;
    if (e == 0 || rng.coin(0.5)) {  // a side box moved onto the path (its size kept)
      ev.kind = Event::Kind::move_box;
      ev.box = moved;
      ev.new_box = s.scene.boxes[moved];
      ev.new_box.centre.x() = x, ev.new_box.centre.y() = y;
      ev.new_box.yaw_deg = moved == 0 ? yaw + rng.uniform(-20, 20) : rng.uniform(0, 90);
    } else {  // a box added there
      ev.kind = Event::Kind::add_box;
      ev.box = s.box_count();
      ev.new_box = random_box(rng, x, y, yaw);
    }
    s.events.push_back(ev);
    t += rng.uniform(4.0, 10.0);
  }
  return s;
}

}  // namespace footlab::planners::replanning
