#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "planners/scene/plan.hpp"
#include "planners/scene/surface_points.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::planners::scene {
namespace {

namespace fs = std::filesystem;

const robot::Robot& hrp2() { return robot::default_robot(); }

Scene square_hole_scene() {
  Scene s;
  s.bounds = {-1, 3, -1, 1};
  s.holes.push_back({{{1.0, -0.5}, {1.5, -0.5}, {1.5, 0.5}, {1.0, 0.5}}});
  s.start = {Side::left, 0, 0, 0};
  s.goal = {2.5, 0, 0.1};
  return s;
}

TEST(Delta, SuccessorAndStepBetweenAreInverse) {
  const Footprint a{Side::left, 0.3, -0.2, 40};
  const Step step{0.21, -0.17, -25};
  const Footprint b = successor(a, step);
  EXPECT_EQ(b.foot, Side::right);
  EXPECT_NEAR(b.theta_deg, 15, 1e-12);
  // By hand: rotate the step by 40 degrees and add the support's position.
  const double c = std::cos(40 * std::numbers::pi / 180), s = std::sin(40 * std::numbers::pi / 180);
  EXPECT_NEAR(b.x, 0.3 + 0.21 * c + 0.17 * s, 1e-12);
  EXPECT_NEAR(b.y, -0.2 + 0.21 * s - 0.17 * c, 1e-12);
  const Step back = step_between(a, b);
  EXPECT_NEAR(back.x, step.x, 1e-12);
  EXPECT_NEAR(back.y, step.y, 1e-12);
  EXPECT_NEAR(back.theta_deg, step.theta_deg, 1e-12);
}

TEST(Sole, TouchingAHoleIsCollisionAndOneUlpAwayIsNot) {
  Scene s = square_hole_scene();
  const Footprint f{Side::left, 0.5, 0.1, 0};
  const double front = sole_outline(hrp2(), f)[1].x();  // the sole's front edge, as computed
  s.holes = {{{{front, -0.5}, {1.5, -0.5}, {1.5, 0.5}, {front, 0.5}}}};
  EXPECT_FALSE(sole_free(s, hrp2(), f));  // closed sets that share an edge meet
  const double next = std::nextafter(front, 2.0);
  s.holes = {{{{next, -0.5}, {1.5, -0.5}, {1.5, 0.5}, {next, 0.5}}}};
  EXPECT_TRUE(sole_free(s, hrp2(), f));
  s = square_hole_scene();
  EXPECT_FALSE(sole_free(s, hrp2(), {Side::left, 1.25, 0, 0}));     // inside the hole
  EXPECT_FALSE(sole_free(s, hrp2(), {Side::left, 1.25, 0.5, 90}));  // across its edge
  EXPECT_TRUE(sole_free(s, hrp2(), {Side::left, 1.25, 0.75, 0}));
  EXPECT_FALSE(sole_free(s, hrp2(), {Side::left, 2.95, 0, 0}));     // leaves the bounds
}

TEST(Sole, AHoleInsideTheSoleIsCollision) {
  Scene s = square_hole_scene();
  s.holes = {{{{0.99, -0.01}, {1.01, -0.01}, {1.0, 0.01}}}};
  EXPECT_FALSE(sole_free(s, hrp2(), {Side::left, 1.0, 0, 17}));
}

TEST(SurfacePoints, LatticeOnTheFacesCountedOnce) {
  Box b;
  b.centre = {0, 0, 0.5};
  b.size = {0.2, 0.2, 0.2};  // raised: all six faces; 3 points per edge
  EXPECT_EQ(box_surface_points(b, 0.1).size(), 27u - 1u);
  b.centre.z() = 0.1;  // on the floor: the bottom face's interior point is dropped (none here but the centre)
  EXPECT_EQ(box_surface_points(b, 0.1).size(), 27u - 1u - 1u);
  for (const auto& p : box_surface_points(b, 0.1)) {
    const bool on_face = std::abs(std::abs(p.x()) - 0.1) < 1e-12 || std::abs(std::abs(p.y()) - 0.1) < 1e-12 ||
                         std::abs(p.z() - 0.2) < 1e-12 || std::abs(p.z()) < 1e-12;
    EXPECT_TRUE(on_face);
  }
}

TEST(PlanJson, RoundTripAndReplayOfDelta) {
  Plan p;
  p.found = true;
  p.planner = "rrt";
  p.seed = 0xF000000000000007ull;  // derived seeds use all 64 bits
  p.first_support = Side::left;
  p.steps = {{0.2, -0.19, 10}, {0.25, 0.19, -5}};
  p.footprints = footprints_of({Side::left, 0.1, 0.2, 30}, p.steps);
  p.cost = 2;
  const Plan q = plan_from_json(plan_to_json(p), "PLAN.json");
  ASSERT_EQ(q.footprints.size(), 3u);
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_EQ(q.footprints[2].foot, Side::left);
  EXPECT_DOUBLE_EQ(q.footprints[2].x, p.footprints[2].x);
  support::Json bad = plan_to_json(p);
  bad["footprints"][2]["x"] = bad["footprints"][2]["x"].get<double>() + 0.01;
  EXPECT_THROW(plan_from_json(bad, "PLAN.json"), InputError);
  support::Json not_found = plan_to_json(Plan{});
  not_found["footprints"] = support::Json::array({{{"foot", "left"}, {"x", 0}, {"y", 0}, {"theta_deg", 0}}});
  EXPECT_FALSE(plan_from_json(not_found, "PLAN.json").found);
}

TEST(EnvCli, MalformedScenesGiveOneLineAndExit2) {
  const fs::path dir = fs::temp_directory_path() / "footlab_scene_test";
  fs::create_directories(dir);
  const std::string good = R"({"bounds": [-0.5, 3.5, -1.5, 1.5], "holes": [HOLES], "boxes": [BOXES],
    "start": {"support": "left", "x": 0, "y": 0.1, "theta_deg": 0}, "goal": {"x": 3, "y": 0, "radius": 0.15}EXTRA})";
  auto make = [&](std::string holes, std::string boxes, std::string extra) {
    std::string t = good;
    t.replace(t.find("HOLES"), 5, holes);
    t.replace(t.find("BOXES"), 5, boxes);
    t.replace(t.find("EXTRA"), 5, extra);
    return t;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {make("", "", R"(, "colour": 1)"), "colour: unknown field"},
      {make("", R"({"centre": [2, 0, 0.1], "size": [0.3, 0, 0.2]})", ""), "boxes[0].size[1]"},
      {make("[[0, 1], [1, 1], [0, 0.5], [1, 0.5]]", "", ""), "holes[0]: not a simple polygon"},
      {make("[[-0.2, -0.2], [0.2, -0.2], [0.2, 0.04], [-0.2, 0.04]]", "", ""), "start: the support sole meets a hole"},
      {make("", R"({"centre": [0, -0.09, 0.1], "size": [0.1, 0.1, 0.2]})", ""), "start: the robot standing"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path env = dir / ("bad" + std::to_string(i) + ".json"), svg = dir / ("bad" + std::to_string(i) + ".svg");
    support::write_file_atomic(env, cases[i].first);
    const auto r = testing::run_cli("env render " + env.string() + " -o " + svg.string());
    EXPECT_TRUE(testing::is_one_line_input_error(r)) << r.err;
    EXPECT_NE(r.err.find(cases[i].second), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(svg));
  }
  const fs::path env = dir / "good.json", svg = dir / "good.svg";
  support::write_file_atomic(env, make("", "", ""));
  const auto r = testing::run_cli("env render " + env.string() + " -o " + svg.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(svg));
}

}  // namespace
}  // namespace footlab::planners::scene
