// The distance-field heuristic of A* and ARA* (distance_field.hpp): it never exceeds the fewest
// steps of a small scene solved exhaustively (a tall wall with a gap, a low bar, a hole), it
// blocks a tall box and not a low or a floating one, and the same budget of expansions gives
// the same plan twice.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <unordered_map>

#include "planners/discrete/distance_field.hpp"
#include "planners/discrete/simple_setup.hpp"

namespace footlab::planners::discrete {
namespace {

const robot::Robot& hrp2() { return robot::default_robot(); }

// Straight steps on a 5 cm lattice (no turns): every footprint a plan reaches is a point of a
// finite lattice, so a breadth-first search solves the scene exactly.
const TransitionModel& lattice_model() {
  static const TransitionModel m = [] {
    std::vector<wpg::Placement> steps;
    for (double x : {-0.1, 0.0, 0.1, 0.2, 0.3, 0.35})
      for (double y : {-0.19, -0.29}) steps.push_back({x, y, 0});
    return TransitionModel(std::move(steps), hrp2().gait.via_z);
  }();
  return m;
}

scene::Box box(double x, double y, double z, double lx, double ly, double lz) {
  scene::Box b;
  b.centre = {x, y, z};
  b.size = {lx, ly, lz};
  return b;
}

// A corridor crossed by a low bar (3 cm) and by a wall 30 cm high with a gap, the goal behind
// the wall, and a hole 60 cm wide beside the goal.
scene::Scene wall_scene() {
  scene::Scene s;
  s.name = "wall with a gap";
  s.bounds = {0, 2.4, -0.8, 0.8};
  s.boxes = {box(0.75, 0, 0.015, 0.02, 1.6, 0.03),         // the low bar
             box(1.2, -0.45, 0.15, 0.06, 0.7, 0.3),       // the wall, y in [-0.8, -0.1]
             box(1.2, 0.75, 0.15, 0.06, 0.1, 0.3)};       // and y in [0.7, 0.8]: the gap [-0.1, 0.7]
  scene::Hole hole;
  hole.vertices = {{1.6, 0.1}, {2.2, 0.1}, {2.2, 0.75}, {1.6, 0.75}};
  s.holes = {hole};
  s.start = {Side::left, 0.3, -0.4, 0};
  s.goal = {2.0, -0.4, 0.15};
  scene::validate_scene(s, "wall scene");
  return s;
}

std::uint64_t key(const scene::Footprint& f) {
  const auto ix = static_cast<std::uint64_t>(std::llround(f.x * 1000) + (1 << 20));
  const auto iy = static_cast<std::uint64_t>(std::llround(f.y * 1000) + (1 << 20));
  return (ix << 22) | (iy << 1) | (f.foot == Side::left ? 1u : 0u);
}

// Every footprint reachable from the start by free transitions, and its fewest steps to the goal
// (-1: none), by the setup's own collision check.
struct Solved {
  std::vector<scene::Footprint> states;
  std::vector<int> steps;
};

Solved solve_exhaustively(const SimpleSetup& setup) {
  const scene::Scene& scene = setup.scene();
  const TransitionModel& model = setup.model();
  auto checker = setup.make_checker();
  Solved out;
  std::unordered_map<std::uint64_t, int> id;
  std::vector<std::vector<int>> predecessors;
  auto add = [&](const scene::Footprint& f) {
    auto [it, inserted] = id.try_emplace(key(f), static_cast<int>(out.states.size()));
    if (inserted) out.states.push_back(f), predecessors.emplace_back();
    return it->second;
  };
  add(scene.start);
  for (std::size_t n = 0; n < out.states.size(); ++n) {
    const scene::Footprint from = out.states[n];
    if (scene.reaches_goal(from.x, from.y)) continue;  // plans end there
    for (std::size_t t = 0; t < model.size(); ++t)
      if (checker->free(from, t)) predecessors[add(model.landing(from, t))].push_back(static_cast<int>(n));
  }
  out.steps.assign(out.states.size(), -1);
  std::deque<int> queue;
  for (std::size_t n = 0; n < out.states.size(); ++n)
    if (scene.reaches_goal(out.states[n].x, out.states[n].y)) out.steps[n] = 0, queue.push_back(static_cast<int>(n));
  while (!queue.empty()) {
    const int n = queue.front();
    queue.pop_front();
    for (int p : predecessors[n])
      if (out.steps[p] < 0) out.steps[p] = out.steps[n] + 1, queue.push_back(p);
  }
  return out;
}

TEST(DistanceField, NeverExceedsTheFewestStepsOfASceneSolvedExhaustively) {
  const scene::Scene scene = wall_scene();
  const SimpleSetup setup(hrp2(), scene, lattice_model(), LowerLegModel::direct(hrp2(), lattice_model(), 2), 0.02, 2);
  const Solved solved = solve_exhaustively(setup);
  const DistanceField field(scene, hrp2(), lattice_model());
  const double reach = lattice_model().reach();
  std::size_t solved_states = 0, field_above_euclidean = 0, tight = 0;
  for (std::size_t n = 0; n < solved.states.size(); ++n) {
    if (solved.steps[n] < 0) continue;
    ++solved_states;
    const scene::Footprint& f = solved.states[n];
    const double h = field.steps_lower_bound(f);
    const double euclidean = std::max(0.0, std::hypot(f.x - scene.goal.x, f.y - scene.goal.y) - scene.goal.radius) / reach;
    EXPECT_LE(h, solved.steps[n]) << "at (" << f.x << ", " << f.y << ")";
    EXPECT_LE(euclidean, solved.steps[n]);
    field_above_euclidean += h > std::ceil(euclidean);
    tight += h == solved.steps[n];
  }
  // Not vacuous: the goal is reached from the start (through the gap), from hundreds of states,
  // and behind the wall the field knows more than the straight line.
  const int start_steps = solved.steps[0];
  EXPECT_GT(start_steps, 0);
  EXPECT_GT(solved_states, 200u);
  EXPECT_GT(field_above_euclidean, solved_states / 10);
  EXPECT_GT(tight, 0u);
  EXPECT_GT(field.steps_lower_bound(scene.start), std::ceil((std::hypot(scene.start.x - scene.goal.x, scene.start.y - scene.goal.y) -
                                                              scene.goal.radius) / reach));
}

TEST(DistanceField, BlocksATallBoxNotALowOrAFloatingOne) {
  scene::Scene s;
  s.bounds = {0, 4, -1, 1};
  const double highest = highest_swing(lattice_model());  // 0.10 m: the gait's via_z
  s.boxes = {box(1.0, 0, 0.15, 0.3, 0.3, 0.3),                            // tall
             box(2.0, 0, 0.015, 0.3, 0.3, 0.03),                          // low: stepped over
             box(3.0, 0, 0.9, 0.3, 0.3, 0.6),                             // floating above the knees
             box(1.0, 0.6, (highest - kThesisMargin + 0.005) / 2, 0.3, 0.2, highest - kThesisMargin + 0.005),
             box(2.0, 0.6, (highest - kThesisMargin - 0.005) / 2, 0.3, 0.2, highest - kThesisMargin - 0.005)};
  s.start = {Side::left, 0.3, -0.6, 0};
  s.goal = {3.6, -0.6, 0.2};
  scene::validate_scene(s, "boxes");
  const DistanceField field(s, hrp2(), lattice_model());
  EXPECT_TRUE(field.blocked(1.0, 0));
  EXPECT_TRUE(field.blocked(1.0, 0.6));   // just too high for the highest swing with the margin
  EXPECT_FALSE(field.blocked(2.0, 0));
  EXPECT_FALSE(field.blocked(2.0, 0.6));  // just low enough
  EXPECT_FALSE(field.blocked(3.0, 0));
  // The tall box grows by at most the sole's half width (0.07 m), less the grid's half diagonal.
  EXPECT_TRUE(field.blocked(1.0 + 0.15 + 0.04, 0));
  EXPECT_FALSE(field.blocked(1.0 + 0.15 + hrp2().legs.foot_width / 2, 0));
  EXPECT_NEAR(field.sole_radius(), hrp2().legs.foot_width / 2, 1e-12);
  // Around the tall box, the shortest path is longer than the straight line, never shorter.
  EXPECT_GT(field.cell_distance(0.5, 0), std::hypot(3.6 - 0.5, 0.6) + 0.01);
}

TEST(DistanceField, TheSameExpansionBudgetGivesTheSamePlanTwice) {
  const scene::Scene scene = wall_scene();
  const SimpleSetup setup(hrp2(), scene, lattice_model(), LowerLegModel::direct(hrp2(), lattice_model(), 2), 0.02, 2);
  PlannerSettings settings;
  settings.search.heuristic = Heuristic::distance_field;
  for (const char* planner : {"astar", "arastar"})
    for (std::uint64_t budget : {40u, 100000u}) {
      Termination t;
      t.max_iterations = budget;
      const SolveResult a = setup.solve(planner, 1, t, settings), b = setup.solve(planner, 1, t, settings);
      EXPECT_EQ(a.iterations, b.iterations);
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.plan.found, b.plan.found);
      EXPECT_EQ(a.plan.collision_checks, b.plan.collision_checks);
      ASSERT_EQ(a.plan.footprints.size(), b.plan.footprints.size());
      for (std::size_t k = 0; k < a.plan.footprints.size(); ++k) {
        EXPECT_EQ(a.plan.footprints[k].x, b.plan.footprints[k].x);
        EXPECT_EQ(a.plan.footprints[k].y, b.plan.footprints[k].y);
      }
      if (budget == 40u) {
        EXPECT_LE(a.iterations, 40u);
      }
      if (budget == 100000u) {
        EXPECT_TRUE(a.plan.found) << planner;
        const auto problem = plan_problem(a.plan, scene, setup.model(), *setup.make_checker());
        EXPECT_FALSE(problem) << *problem;
      }
    }
}

}  // namespace
}  // namespace footlab::planners::discrete
