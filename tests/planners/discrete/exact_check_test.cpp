// Plans that never touch an obstacle: thin bars and a raised cable across a corridor at several
// angles, and small boxes whose edges fall between the obstacle points of the fast test (points
// every 10 cm). Every returned plan is checked here independently of the planner's exact check:
// each landing foot's box, seen from above, sampled every 5 mm against the boxes' outlines, and
// the robot's bodies along the plan's whole raw walk against the boxes (not grown).
// Without the exact check, some of these plans do touch a box (the last test), so the checks
// here can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/shortening.hpp"
#include "planners/discrete/simple_setup.hpp"
#include "tests/planners/discrete/corridor_fixtures.hpp"

namespace footlab::planners::discrete {
namespace {

using namespace testing_fixtures;

// The corridor with these boxes and no hole.
scene::Scene corridor(std::vector<scene::Box> boxes) { return testing_fixtures::corridor({}, std::move(boxes)); }

// A bar of section width x height across the corridor through (1.5, 0), turned by `yaw` degrees
// from the corridor's cross direction, long enough to span it.
scene::Box bar(double width, double bottom, double height, double yaw) {
  const double length = 1.6 / std::cos(yaw * std::numbers::pi / 180) + 0.2;
  return box(1.5, 0, bottom + height / 2, width, length, height, yaw);
}

// How many samples of a 5 mm grid over the foot box's outline lie inside a box that comes below
// the foot box's top.
int foot_samples_in_boxes(const scene::Scene& s, const scene::Footprint& f) {
  const robot::Box& foot = hrp2().foot_box;
  const double yaw = f.theta_deg * std::numbers::pi / 180, c = std::cos(yaw), sn = std::sin(yaw);
  int inside = 0;
  for (double u = -foot.size.x() / 2; u <= foot.size.x() / 2 + 1e-9; u += 0.005)
    for (double v = -foot.size.y() / 2; v <= foot.size.y() / 2 + 1e-9; v += 0.005) {
      const double lx = foot.centre.x() + u, ly = foot.centre.y() + v;
      const double x = f.x + c * lx - sn * ly, y = f.y + sn * lx + c * ly;
      for (const scene::Box& b : s.boxes) {
        if (b.bottom() >= foot.centre.z() + foot.size.z() / 2) continue;
        const double by = b.yaw_deg * std::numbers::pi / 180;
        const double dx = x - b.centre.x(), dy = y - b.centre.y();
        const double bx = std::cos(by) * dx + std::sin(by) * dy, bl = -std::sin(by) * dx + std::cos(by) * dy;
        if (std::abs(bx) <= b.size.x() / 2 && std::abs(bl) <= b.size.y() / 2) ++inside;
      }
    }
  return inside;
}

// Empty if the plan touches nothing; otherwise what touches.
std::string contact(const scene::Scene& s, const scene::Plan& plan) {
  for (std::size_t k = 1; k < plan.footprints.size(); ++k)
    if (const int n = foot_samples_in_boxes(s, plan.footprints[k])) return "footprint " + std::to_string(k) + " on a box (" + std::to_string(n) + " samples)";
  const scene::RobotBoxCollision boxes(hrp2(), s);
  const wpg::Sequence walk = plan_walk(hrp2(), plan);
  if (!motion_free(hrp2(), s, boxes, walk, 0, walk.duration())) return "a body meets a box along the raw walk";
  return "";
}

std::vector<scene::Scene> thin_obstacle_scenes() {
  std::vector<scene::Scene> scenes;
  for (double yaw : {0.0, 20.0, 40.0}) scenes.push_back(corridor({bar(0.04, 0, 0.05, yaw)}));  // a bar on the floor
  scenes.push_back(corridor({bar(0.02, 0.03, 0.02, 10)}));  // a cable 3 cm above the floor
  // Toys 6 cm wide and 12 cm tall: with points every 10 cm only their corners carry points.
  scenes.push_back(corridor({box(1.2, 0.15, 0.06, 0.06, 0.06, 0.12, 30), box(1.6, -0.05, 0.06, 0.06, 0.06, 0.12, 10),
                             box(2.0, 0.2, 0.06, 0.06, 0.06, 0.12, 50), box(1.4, -0.35, 0.06, 0.06, 0.06, 0.12)}));
  return scenes;
}

TEST(ExactCheck, NoReturnedPlanTouchesAThinObstacle) {
  std::uint64_t rejected = 0;
  for (const scene::Scene& s : thin_obstacle_scenes()) {
    const SimpleSetup setup(hrp2(), s, model(), direct_legs(), 0.10);
    for (std::uint64_t seed : {1, 2, 3}) {
      Termination t;
      t.max_iterations = 60000;
      const SolveResult r = setup.solve("rrt", seed, t);
      ASSERT_TRUE(r.plan.found) << "seed " << seed;
      EXPECT_EQ(contact(s, r.plan), "") << "seed " << seed;
      rejected += r.plan.exact_rejections;
    }
  }
  // The fast test lets some transitions through that the exact check refuses.
  EXPECT_GT(rejected, 0u);
}

TEST(ExactCheck, WithoutItSomePlanTouches) {
  // The same planners with the exact check switched off: the independent check above must find a
  // plan that touches a box, or it could not fail.
  int touching = 0;
  for (const scene::Scene& s : thin_obstacle_scenes()) {
    const SimpleSetup setup(hrp2(), s, model(), direct_legs(), 0.10);
    for (std::uint64_t seed : {1, 2, 3}) {
      auto checker = setup.make_checker();
      checker->set_verifier(nullptr);
      auto planner = make_planner("rrt", s, model(), seed);
      planner->setup({&s, &hrp2(), checker.get()});
      Termination t;
      t.max_iterations = 60000;
      planner->solve(t);
      if (planner->plan().found && !contact(s, planner->plan()).empty()) ++touching;
    }
  }
  EXPECT_GT(touching, 0);
}

TEST(Shortening, NeverLongerNeverInvalid) {
  // Shortened plans have at most the first plan's steps, and every step passes a fresh exact
  // check and the replay of plan_problem.
  const scene::Scene s = corridor({box(1.5, -0.3, 0.3, 0.3, 0.9, 0.6), bar(0.04, 0, 0.05, 20)});
  const SimpleSetup setup(hrp2(), s, model(), direct_legs(), 0.05);
  const StepVerifier verifier(hrp2(), s, model());
  int first_plans_within_bound = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    Termination t;
    t.max_iterations = 200000;
    const SolveResult r = setup.solve("rrt", seed, t);
    ASSERT_TRUE(r.plan.found);
    ASSERT_TRUE(r.plan.steps_first);
    EXPECT_LE(r.plan.steps.size(), *r.plan.steps_first) << "seed " << seed;
    // The checks until the first plan are part of all the checks, the shortening's come after;
    // PLAN.json keeps them.
    ASSERT_TRUE(r.plan.checks_first);
    EXPECT_GT(*r.plan.checks_first, 0u);
    EXPECT_LT(*r.plan.checks_first, r.plan.collision_checks) << "seed " << seed;
    EXPECT_EQ(scene::plan_from_json(scene::plan_to_json(r.plan), "PLAN.json").checks_first, r.plan.checks_first);
    // Without the shortening, a first plan within the stop rule's bound ends the search: its
    // checks are all the checks.
    PlannerSettings first_plan_only;
    first_plan_only.shorten = false;
    const SolveResult unshortened = setup.solve("rrt", seed, t, first_plan_only);
    ASSERT_TRUE(unshortened.plan.found && unshortened.plan.checks_first && unshortened.plan.steps_first);
    EXPECT_LE(*unshortened.plan.checks_first, unshortened.plan.collision_checks);
    if (*unshortened.plan.steps_first <= step_bound(s, model(), first_plan_only.path_factor)) {
      EXPECT_EQ(*unshortened.plan.checks_first, unshortened.plan.collision_checks) << "seed " << seed;
      ++first_plans_within_bound;
    }
    expect_plan_valid(setup, verifier, s, r.plan, "seed " + std::to_string(seed));
  }
  EXPECT_GT(first_plans_within_bound, 0);
}

}  // namespace
}  // namespace footlab::planners::discrete

namespace footlab::planners::discrete {
namespace {

TEST(ExactCheck, EveryTransitionOfTheSwingModelIsFreeOnAnEmptyFloor) {
  // The exact check refuses only what the scene forbids: on a floor with no box and no hole
  // every transition of the planners' model passes, from either foot.
  static const TransitionModel swing = default_swing_model(hrp2(), 2);
  scene::Scene s = corridor({});
  s.bounds = {-5, 5, -5, 5};
  const StepVerifier verifier(hrp2(), s, swing);
  std::size_t refused = 0;
  for (std::size_t t = 0; t < swing.size(); ++t)
    for (Side side : {Side::left, Side::right}) refused += !verifier.free({side, 0, 0, 0}, t);
  EXPECT_EQ(refused, 0u) << "of " << 2 * swing.size();
}

}  // namespace
}  // namespace footlab::planners::discrete
