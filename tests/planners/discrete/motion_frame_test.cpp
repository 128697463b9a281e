// The motion of a plan (plan discrete --traj) is written in the scene's frame: the first
// sample's support foot on the start (footprints[0]), the waist columns replaying the legs.
#include <gtest/gtest.h>

#include <filesystem>

#include "planners/discrete/plan_motion.hpp"
#include "planners/scene/plan.hpp"
#include "support/json.hpp"
#include "tests/cli_runner.hpp"
#include "tests/planners/motion_file.hpp"

namespace footlab::planners::discrete {
namespace {

TEST(PlanMotion, TrajCsvIsInTheScenesFrame) {
  const robot::Robot& robot = robot::default_robot();
  scene::Scene scene;
  scene.bounds = {-2, 4, -2, 4};
  scene.start = {Side::right, 1.25, -0.5, 30};  // turned and away from the origin
  scene::Plan plan;
  plan.found = true;
  plan.first_support = Side::right;
  plan.steps = {{0.15, 0.19, 10}, {0.15, -0.19, 0}, {0.0, 0.19, 0}};
  plan.footprints = scene::footprints_of(scene.start, plan.steps);
  const auto dir = testing::fresh_dir("plan-motion-frame");
  const wpg::Sequence seq = plan_walk(robot, plan);
  write_motion(dir / "TRAJ.csv", robot, plan, scene, seq, false);
  const testing::MotionFile f = testing::read_motion_file(dir / "TRAJ.csv");
  const scene::Footprint& first = plan.footprints[0];
  testing::expect_first_support_at(f, first.foot, first.x, first.y, first.theta_deg);
  testing::expect_legs_replay(f, robot);
  // The last sample stands on the last two footprints.
  const scene::Footprint& last = plan.footprints.back();
  const std::string p = last.foot == Side::left ? "lf_" : "rf_";
  EXPECT_NEAR(f.at(f.rows.size() - 1, p + "x"), last.x, 1e-9);
  EXPECT_NEAR(f.at(f.rows.size() - 1, p + "y"), last.y, 1e-9);
  EXPECT_EQ(support::read_json_file(dir / "TRAJ.json")["frame"], "scene");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace footlab::planners::discrete
