// The motion of a plan (plan discrete --traj) is written in the scene's frame: the first
// sample's support foot on the start (footprints[0]), the waist columns replaying the legs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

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

// first_collision, the test a plan's motion of any generator passes before it is written: none
// on a free floor, the time of the first sample whose bodies meet a box across the walk.
TEST(PlanMotion, FirstCollisionFindsABoxAcrossTheWalk) {
  const robot::Robot& robot = robot::default_robot();
  scene::Scene scene;
  scene.bounds = {-2, 4, -2, 4};
  scene.start = {Side::left, 0, 0, 0};
  scene::Plan plan;
  plan.found = true;
  plan.first_support = Side::left;
  plan.steps = {{0.25, -0.19, 0}, {0.25, 0.19, 0}, {0.25, -0.19, 0}, {0.25, 0.19, 0}};
  plan.footprints = scene::footprints_of(scene.start, plan.steps);
  const std::vector<wpg::Sample> samples = wpg::sample(robot, plan_walk(robot, plan), robot.gait.sample_dt);
  const robot::SelfCollision self(robot);
  EXPECT_FALSE(first_collision(robot, scene, scene::RobotBoxCollision(robot, scene), samples, &self));
  scene::Scene walled = scene;
  scene::Box wall;
  wall.centre = {0.5, 0, 0.25}, wall.size = {0.05, 2, 0.5};
  walled.boxes.push_back(wall);
  const std::optional<double> t = first_collision(robot, walled, scene::RobotBoxCollision(robot, walled), samples, &self);
  ASSERT_TRUE(t);
  EXPECT_GT(*t, 0.0);
  EXPECT_LT(*t, samples.back().t);
}

TEST(PlanMotion, PlanDiscreteWritesThePreviewMotionOnlyClearOfTheScene) {
  const std::filesystem::path root = FOOTLAB_SOURCE_DIR;
  const auto dir = testing::fresh_dir("plan-motion-preview");
  const std::string traj = (dir / "TRAJ.csv").string();
  const auto r = testing::run_cli("plan discrete " + (root / "examples/cable-10cm.json").string() +
                                  " --no-shorten --lower-swings --jobs 2 --seed 1 --traj " + traj + " --generator preview");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Seed 1's first plan over the cable (the thesis's stop rule): its preview motion is clear of
  // the scene and passes every check (docs/wpg.md "Speed"). Not every plan's is: the default
  // seed's first plan brings the legs within 0.6 mm of each other at its second swing (the
  // preview's CoM leads the half-steps' the plan was checked with), and the shortened plan's
  // preview swing meets the cable (the next test).
  ASSERT_NE(r.out.find("preview motion, execution"), std::string::npos) << r.out;
  ASSERT_TRUE(std::filesystem::exists(traj));
  const support::Json doc = support::read_json_file(dir / "TRAJ.json");
  EXPECT_EQ(doc["generator"], "preview");
  EXPECT_EQ(doc["frame"], "scene");
  EXPECT_TRUE(doc["scene_clear"].get<bool>());
  EXPECT_TRUE(doc["checks"]["passes"].get<bool>()) << doc["checks"].dump(1);
  EXPECT_LE(doc["seconds_per_step"].get<double>(), 1.3);
  const testing::MotionFile f = testing::read_motion_file(traj);
  testing::expect_legs_replay(f, robot::default_robot());
  const auto bad = testing::run_cli("plan discrete " + (root / "examples/cable-10cm.json").string() + " --traj " + traj +
                                    " --generator preview --smooth");
  EXPECT_TRUE(testing::is_one_line_input_error(bad)) << bad.err;
  std::filesystem::remove_all(dir);
}

// --dynamic-filter on a plan's half-steps: the filtered motion is kept only if it stays clear of
// the scene; TRAJ.json says what the filter did, and the legs replay from the moved waist.
TEST(PlanMotion, DynamicFilterOnAPlansHalfSteps) {
  const std::filesystem::path root = FOOTLAB_SOURCE_DIR;
  const auto dir = testing::fresh_dir("plan-motion-filter");
  const std::string traj = (dir / "TRAJ.csv").string(), env = (root / "examples/setup1-bedroom.json").string();
  const auto r = testing::run_cli("plan discrete " + env + " --jobs 2 --seed 2 --traj " + traj + " --dynamic-filter");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("dynamic filter"), std::string::npos) << r.out;
  const support::Json doc = support::read_json_file(dir / "TRAJ.json");
  ASSERT_TRUE(doc.contains("dynamic_filter")) << doc.dump(1);
  const support::Json& filter = doc["dynamic_filter"];
  // This plan's strides reach 0.35 m: the legs stop the filter after its first pass (docs/wpg.md).
  EXPECT_LT(filter["max_zmp_deviation_after_m"].get<double>(), filter["max_zmp_deviation_before_m"].get<double>());
  EXPECT_TRUE(filter["kept"].get<bool>()) << filter.dump();
  const testing::MotionFile f = testing::read_motion_file(traj);
  double largest = 0;
  for (std::size_t i = 0; i < f.rows.size(); ++i)
    largest = std::max(largest, std::hypot(f.at(i, "waist_x") - f.at(i, "com_x"), f.at(i, "waist_y") - f.at(i, "com_y")));
  EXPECT_GT(largest, 0.001);
  EXPECT_NEAR(largest, filter["max_waist_offset_m"].get<double>(), 1e-6);
  testing::expect_legs_replay(f, robot::default_robot());
  for (const std::string& flags : {std::string(" --dynamic-filter"), " --traj " + traj + " --dynamic-filter --generator preview"}) {
    const auto bad = testing::run_cli("plan discrete " + env + flags);
    EXPECT_TRUE(testing::is_one_line_input_error(bad)) << flags << ": " << bad.err;
  }
  std::filesystem::remove_all(dir);
}

TEST(Shortening, KeepsToTheFloorBesideAHole) {
  // `plan discrete` on Setup 2, default seed: the RRT's first plan (52 steps) winds round the
  // start along the floor's border and passes between the U-shaped hole and the box above it. The
  // tube around it covers the hole's edge and the ground beyond the bounds; the shortening's order
  // follows the floor (PlanShortener::tube_weight: not beyond the bounds, four times the cost over
  // a hole) and finds a plan within 1.3x of A*'s 14 steps. With an order through the tube alone,
  // 95 % of its pops landed beyond the bounds or in the hole, and it kept the 52 steps.
  const auto dir = testing::fresh_dir("shortening-floor");
  const std::filesystem::path env = std::filesystem::path(FOOTLAB_SOURCE_DIR) / "examples/setup2-local-minimum.json";
  const auto r = testing::run_cli("plan discrete " + env.string() + " --jobs 2 -o " + (dir / "PLAN.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json plan = support::read_json_file(dir / "PLAN.json");
  EXPECT_GT(plan["steps_first"].get<int>(), 40);
  EXPECT_LE(plan["steps"].size(), 18u);
  std::filesystem::remove_all(dir);
}

// `plan discrete` on examples/<example>.json with --lower-swings and the preview generator: what
// it printed, and whether it wrote TRAJ.csv.
struct PreviewRun {
  testing::CliResult cli;
  bool written = false;
};
PreviewRun plan_with_preview(const std::string& example) {
  const auto dir = testing::fresh_dir("plan-motion-preview-" + example);
  const std::string traj = (dir / "TRAJ.csv").string();
  const std::filesystem::path env = std::filesystem::path(FOOTLAB_SOURCE_DIR) / "examples" / (example + ".json");
  PreviewRun run{testing::run_cli("plan discrete " + env.string() + " --lower-swings --jobs 2 --traj " + traj + " --generator preview")};
  run.written = std::filesystem::exists(traj);
  std::filesystem::remove_all(dir);
  return run;
}

TEST(PlanMotion, ThePreviewSwingPassesTheViaPointOverTheCable) {
  // Six steps over the cable: the preview swing passes the via point beside the support foot, as
  // the half-steps do, and clears the cable (a straight swing from lift-off to landing met it).
  const PreviewRun r = plan_with_preview("cable-10cm");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
  EXPECT_NE(r.cli.out.find("6 steps"), std::string::npos) << r.cli.out;
  EXPECT_NE(r.cli.out.find("clear of the scene, checks pass"), std::string::npos) << r.cli.out;
  EXPECT_TRUE(r.written);
}

TEST(PlanMotion, APreviewMotionThatMeetsTheSceneIsRefusedAndNotWritten) {
  // Setup 2's plan (default seed): the preview swing of one step, whose path is not the
  // half-steps' (a parabola through their via point), meets the scene. Nothing written; the
  // half-step motion is said to be clear.
  const PreviewRun r = plan_with_preview("setup2-local-minimum");
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.err;
  EXPECT_NE(r.cli.out.find("preview motion: meets the scene"), std::string::npos) << r.cli.out;
  EXPECT_NE(r.cli.out.find("the plan's half-step motion clear"), std::string::npos) << r.cli.out;
  EXPECT_FALSE(r.written);
}

}  // namespace
}  // namespace footlab::planners::discrete
