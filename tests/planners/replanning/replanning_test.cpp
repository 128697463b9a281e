// The replanner of §5.4 (item 6 of issue 17): executed samples never altered, continuous
// splices, events that do not touch the plan, obstacles removed, an unreachable goal, bad input;
// and the audit's geometry.
#include <gtest/gtest.h>

#include "planners/discrete/swept_volume.hpp"
#include "planners/replanning/collision_audit.hpp"
#include "planners/replanning/loop.hpp"
#include "planners/replanning/run_files.hpp"
#include "support/files.hpp"
#include "tests/cli_runner.hpp"
#include "tests/planners/motion_file.hpp"

namespace footlab::planners::replanning {
namespace {

const robot::Robot& hrp2() { return robot::default_robot(); }

const discrete::SimpleSetup& base() {
  static const scene::Scene empty = [] {
    scene::Scene s;
    s.bounds = {0, 4, -1.2, 1.2};
    s.start = {Side::left, 0.4, 0.1, 0};
    s.goal = {3.0, 0.1, 0.2};
    return s;
  }();
  static const discrete::TransitionModel model{discrete::default_transition_model(hrp2(), 2), hrp2().gait.via_z};
  static const discrete::SimpleSetup setup(hrp2(), empty, model, discrete::LowerLegModel::direct(hrp2(), model, 2), 0.1, 2);
  return setup;
}

Scenario scenario(const std::string& events, const std::string& boxes = R"([{"centre": [1.6, 1.0, 0.09], "size": [1.0, 0.08, 0.08]}])",
                  const std::string& extra = "") {
  const std::string text = R"({"name": "test", "bounds": [0.0, 3.2, -1.2, 1.2], "boxes": )" + boxes +
                           R"(, "start": {"support": "left", "x": 0.4, "y": 0.1, "theta_deg": 0},
      "goal": {"x": 2.8, "y": 0.1, "radius": 0.2}, "events": )" + events + extra + "}";
  return scenario_from_json(support::parse_json(text, "SCENARIO.json"), "SCENARIO.json");
}

const char* kBarAcross = R"([{"t": 2.5, "box": 0, "centre": [1.9, 0.1, 0.09], "yaw_deg": 90}])";

bool same_state(const wpg::State& a, const wpg::State& b) {
  return a.com == b.com && a.com_velocity == b.com_velocity && a.zmp == b.zmp && a.foot[0] == b.foot[0] &&
         a.foot[1] == b.foot[1] && a.waist_yaw == b.waist_yaw;
}

TEST(Replanning, ARepairNeverAltersAnExecutedSample) {
  const Scenario s = scenario(kBarAcross);
  const auto run = run_scenario(s, base(), {});
  ASSERT_TRUE(run.planned);
  ASSERT_EQ(run.events.size(), 1u);
  ASSERT_TRUE(run.events[0].detected_t.has_value());  // the bar crosses the plan
  ASSERT_TRUE(run.events[0].ready_t.has_value());
  ASSERT_FALSE(run.splices.empty());
  // Every hand-over equals its predecessor before its splice, which is after its arrival: so the
  // motion at the end reproduces every sample played, bit for bit.
  for (const wpg::Sample& played : run.executed)
    ASSERT_TRUE(same_state(played.state, run.final_motion.seq.at(played.t))) << "t = " << played.t;
  for (const Splice& sp : run.splices) EXPECT_GE(sp.t, sp.ready_t);
  EXPECT_TRUE(run.reached_goal);
  EXPECT_TRUE(audit_collisions(hrp2(), s, run).empty());
}

TEST(Replanning, TheSpliceIsContinuousAndTheMotionBeforeItUnchanged) {
  const Scenario s = scenario(kBarAcross);
  Replanner planner(base(), s.settings, 7);
  Work w;
  const scene::Scene start = scene_of(s, world_after(s, 0)), moved = scene_of(s, world_after(s, 1));
  const auto motion = planner.initial(start, w);
  ASSERT_TRUE(motion);
  ASSERT_FALSE(planner.still_valid(*motion, moved, 2.5, w));
  const auto h = planner.repair(*motion, moved, 2.5, w);
  ASSERT_TRUE(h);
  EXPECT_NE(h->kind, "stop");
  EXPECT_GE(h->splice_t, 2.5 + s.settings.commit_s);
  const wpg::State a = motion->seq.at(h->splice_t), b = h->motion.seq.at(h->splice_t);
  EXPECT_LE((a.com - b.com).norm(), 1e-9);
  EXPECT_LE((a.com_velocity - b.com_velocity).norm(), 1e-9);
  for (double t = 0; t < h->splice_t; t += 0.005) ASSERT_TRUE(same_state(motion->seq.at(t), h->motion.seq.at(t)));
  // And the repaired motion is free in the moved scene.
  EXPECT_TRUE(planner.still_valid(h->motion, moved, h->splice_t, w));
}

TEST(Replanning, AnEventThatDoesNotTouchThePlanChangesNothing) {
  const auto quiet = run_scenario(scenario("[]"), base(), {});
  const auto moved = run_scenario(scenario(R"([{"t": 3.0, "box": 0, "centre": [1.6, -1.0, 0.09]}])"), base(), {});
  ASSERT_EQ(moved.events.size(), 1u);
  EXPECT_FALSE(moved.events[0].detected_t.has_value());
  EXPECT_TRUE(moved.events[0].repair.empty());
  ASSERT_EQ(quiet.executed.size(), moved.executed.size());
  for (std::size_t i = 0; i < quiet.executed.size(); ++i)
    ASSERT_TRUE(same_state(quiet.executed[i].state, moved.executed[i].state));
}

TEST(Replanning, RunCsvIsInTheScenesFrameWithTheFloatingBase) {
  const Scenario s = scenario("[]");
  const auto run = run_scenario(s, base(), {});
  ASSERT_TRUE(run.planned);
  const auto csv = testing::fresh_dir("run-frame") / "RUN.csv";
  write_run_csv(csv, hrp2(), run, s);
  const testing::MotionFile f = testing::read_motion_file(csv);
  const scene::Footprint& start = s.scene.start;
  testing::expect_first_support_at(f, start.foot, start.x, start.y, start.theta_deg);
  testing::expect_legs_replay(f, hrp2());
  std::filesystem::remove_all(csv.parent_path());
}

TEST(Replanning, RemovingEveryObstacleLeavesThePlanValid) {
  const Scenario s = scenario(R"([{"t": 1.0, "box": 0, "remove": true}, {"t": 2.0, "box": 1, "remove": true}])",
                              R"([{"centre": [1.6, 0.7, 0.1], "size": [0.3, 0.3, 0.2]},
                                  {"centre": [1.6, -0.5, 0.1], "size": [0.3, 0.3, 0.2]}])");
  const auto run = run_scenario(s, base(), {});
  ASSERT_TRUE(run.planned);
  for (const EventRecord& r : run.events) EXPECT_FALSE(r.detected_t.has_value());
  EXPECT_TRUE(run.reached_goal);
  EXPECT_TRUE(audit_collisions(hrp2(), s, run).empty());
}

TEST(Replanning, AnUnreachableGoalIsReportedAndTheRobotStopsInDoubleSupport) {
  // The goal moved under a box 60 cm high that covers it: no sole can land there.
  const Scenario s = scenario(R"([{"t": 2.0, "goal": {"x": 2.8, "y": -0.9, "radius": 0.1}}])",
                              R"([{"centre": [2.8, -0.9, 0.3], "size": [0.6, 0.5, 0.6]}])");
  const auto run = run_scenario(s, base(), {});
  ASSERT_TRUE(run.planned);
  ASSERT_TRUE(run.events[0].detected_t.has_value());
  EXPECT_EQ(run.events[0].repair, "stop");
  EXPECT_FALSE(run.reached_goal);
  const wpg::State& last = run.executed.back().state;
  EXPECT_LT(last.foot[0].z(), 1e-6);  // both feet on the floor
  EXPECT_LT(last.foot[1].z(), 1e-6);
  EXPECT_LT(last.com_velocity.norm(), 1e-6);
  EXPECT_TRUE(audit_collisions(hrp2(), s, run).empty());
}

TEST(Scenario, MalformedScenariosGiveOneLineAndExit2) {
  const auto dir = std::filesystem::temp_directory_path() / "footlab-replan-test";
  std::filesystem::create_directories(dir);
  const std::string env = R"("bounds": [0, 3, -1, 1], "boxes": [{"centre": [1.5, 0.8, 0.1], "size": [0.2, 0.2, 0.2]}],
      "start": {"support": "left", "x": 0.4, "y": 0, "theta_deg": 0}, "goal": {"x": 2.5, "y": 0, "radius": 0.2})";
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"("events": [{"t": 1, "box": 3, "centre": [1, 1, 0.1]}])", "events[0].box"},
      {R"("events": [{"t": 2, "box": 0, "remove": true}, {"t": 1, "box": 0, "remove": true}])", "events[1].t"},
      {R"("events": [{"t": 1, "box": 0, "remove": true}, {"t": 2, "box": 0, "centre": [1, 1, 0.1]}])", "events[1].box"},
      {R"("events": [{"t": 1, "box": 0, "centre": [1, 1, 0.1], "remove": true}])", "events[0]"},
      {R"("events": [{"t": 1, "add_box": {"centre": [1, 1, 0.1], "size": [0.2, 0, 0.2]}}])", "events[0].add_box.size[1]"},
      {R"("events": [{"t": 1, "goal": {"x": 9, "y": 0, "radius": 0.2}}])", "events[0].goal"},
      {R"("events": [], "planner": {"name": "dijkstra"})", "planner.name"},
      {R"("events": [], "colour": 1)", "colour"},
  };
  for (const auto& [events, field] : cases) {
    const auto path = dir / "SCENARIO.json";
    support::write_file_atomic(path, "{" + env + ", " + events + "}");
    const auto out = dir / "RUN.csv";
    std::filesystem::remove(out);
    const footlab::testing::CliResult r = footlab::testing::run_cli("replan " + path.string() + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 2) << events;
    EXPECT_NE(r.err.find("footlab: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << field << " in " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(Audit, GeometryOfCapsulesAndBoxes) {
  scene::Box b;
  b.centre = {0, 0, 0.5};
  b.size = {1, 2, 1};
  b.yaw_deg = 90;  // now 2 m along x, 1 m along y
  const Obb o = obb_of(b);
  EXPECT_NEAR(point_box_distance({1.5, 0, 0.5}, o), 0.5, 1e-12);
  EXPECT_NEAR(point_box_distance({0, 1.5, 0.5}, o), 1.0, 1e-12);
  EXPECT_NEAR(segment_box_distance({-3, 0.8, 0.5}, {3, 0.8, 0.5}, o), 0.3, 1e-9);
  EXPECT_NEAR(segment_box_distance({1.3, -3, 1.4}, {1.3, 3, 1.4}, o), 0.5, 1e-9);
  Obb small{{1.05, 0, 0.5}, {0.1, 0.1, 0.1}, Eigen::Matrix3d::Identity()};
  EXPECT_TRUE(boxes_overlap(o, small));
  small.centre.x() = 1.1 + 1e-9;
  EXPECT_FALSE(boxes_overlap(o, small));
  small.centre.x() = 1.0;
  small.axes = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(boxes_overlap(o, small));
}

}  // namespace
}  // namespace footlab::planners::replanning
