#pragma once
// What the discrete planners' tests share: the robot, the model at the gait's via_z with its
// direct lower-leg test (built once per test binary), boxes and a 3 m corridor.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "planners/discrete/simple_setup.hpp"

namespace footlab::planners::discrete::testing_fixtures {

inline const robot::Robot& hrp2() { return robot::default_robot(); }

inline const TransitionModel& model() {
  static const TransitionModel m{default_transition_model(hrp2(), 2), hrp2().gait.via_z};
  return m;
}

inline const LowerLegModel& direct_legs() {
  static const LowerLegModel legs = LowerLegModel::direct(hrp2(), model(), 2);
  return legs;
}

inline scene::Box box(double x, double y, double z, double lx, double ly, double lz, double yaw = 0) {
  scene::Box b;
  b.centre = {x, y, z};
  b.size = {lx, ly, lz};
  b.yaw_deg = yaw;
  return b;
}

// A corridor x in [0, 3], y in [-0.8, 0.8] with the given holes and boxes.
inline scene::Scene corridor(std::vector<scene::Hole> holes, std::vector<scene::Box> boxes) {
  scene::Scene s;
  s.bounds = {0, 3, -0.8, 0.8};
  s.holes = std::move(holes);
  s.boxes = std::move(boxes);
  s.start = {robot::Side::left, 0.4, 0.1, 0};
  s.goal = {2.6, 0.1, 0.2};
  scene::validate_scene(s, "test scene");
  return s;
}

// A returned plan replays (plan_problem, with a fresh checker of `setup`) and each of its steps
// passes `verifier`, the exact check, afresh. The model's first swing heights (model()).
inline void expect_plan_valid(const SimpleSetup& setup, const StepVerifier& verifier, const scene::Scene& s,
                              const scene::Plan& plan, const std::string& label) {
  auto checker = setup.make_checker();
  EXPECT_FALSE(plan_problem(plan, s, model(), *checker)) << label;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const auto index = model().find(plan.steps[k], plan.footprints[k].foot, model().swings[0]);
    ASSERT_TRUE(index) << label << " step " << k;
    EXPECT_TRUE(verifier.free(plan.footprints[k], *index)) << label << " step " << k;
  }
}

}  // namespace footlab::planners::discrete::testing_fixtures
