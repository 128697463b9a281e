// The discrete planners (item 7 of issue 14): delta and the mirror symmetry of the checker,
// plans made of model transitions that the direct check finds free, a gap narrower than a sole,
// a closed room, malformed input, and the same plan at any thread count.
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/simple_setup.hpp"
#include "tests/planners/discrete/corridor_fixtures.hpp"
#include "support/files.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::planners::discrete {
namespace {

namespace fs = std::filesystem;

using namespace testing_fixtures;

TEST(Model, RightSupportTransitionsAreTheMirrorImages) {
  const TransitionModel& m = model();
  ASSERT_GT(m.size(), 100u);  // a real model, not a handful of transitions (177 with our robot)
  for (std::size_t i = 0; i < m.size(); i += 17) {
    const scene::Step l = m.step(i, Side::left), r = m.step(i, Side::right);
    EXPECT_EQ(r.x, l.x);
    EXPECT_EQ(r.y, -l.y);
    EXPECT_EQ(r.theta_deg, -l.theta_deg);
    EXPECT_LT(l.y, 0);  // from the left foot, the right foot lands on the right
  }
}

// The checker answers the same for a transition from a left support in a scene and for the
// mirrored transition from the mirrored right support in the mirrored scene.
TEST(Checker, MirrorSymmetry) {
  const scene::Scene s = corridor({{{{1.0, -0.2}, {1.3, -0.25}, {1.2, 0.1}}}},
                                  {box(0.85, -0.1, 0.04, 0.1, 0.3, 0.08, 20), box(1.15, -0.05, 0.3, 0.2, 0.2, 0.6)});
  scene::Scene m = s;
  for (auto& h : m.holes)
    for (auto& v : h.vertices) v.y() = -v.y();
  for (auto& b : m.boxes) b.centre.y() = -b.centre.y(), b.yaw_deg = -b.yaw_deg;
  m.start = {Side::right, 0.4, -0.1, 0};
  m.goal.y = -m.goal.y;
  const SimpleSetup a(hrp2(), s, model(), direct_legs(), 0.03), b(hrp2(), m, model(), direct_legs(), 0.03);
  auto ca = a.make_checker(), cb = b.make_checker();
  std::size_t blocked = 0;
  for (double x : {0.5, 0.7, 0.9}) {
    const scene::Footprint from{Side::left, x, 0.1, 10}, mirrored{Side::right, x, -0.1, -10};
    for (std::size_t i = 0; i < model().size(); ++i) {
      const bool fa = ca->free(from, i), fb = cb->free(mirrored, i);
      EXPECT_EQ(fa, fb) << "transition " << i << " from x = " << x;
      blocked += !fa;
    }
  }
  EXPECT_GT(ca->counts().lower_leg_rejections, 0u);  // the scene tests every part of the checker
  EXPECT_GT(ca->counts().upper_body_rejections, 0u);
  EXPECT_GT(ca->counts().sole_rejections, 0u);
  EXPECT_LT(blocked, 3 * model().size());
}

TEST(Planners, EveryStepIsAModelTransitionFreeByTheDirectCheck) {
  const scene::Scene s = corridor({{{{1.2, -0.8}, {1.6, -0.8}, {1.6, 0.0}, {1.2, 0.0}}}},
                                  {box(1.9, 0.3, 0.06, 0.15, 0.15, 0.12), box(1.4, 0.45, 0.03, 0.05, 0.7, 0.06)});
  const SimpleSetup setup(hrp2(), s, model(), direct_legs(), 0.05);
  PlannerSettings settings;  // coarse lattice cells, so that A* and ARA* end quickly
  settings.search.cell_xy = 0.1;
  settings.search.cell_theta_deg = 30;
  for (const std::string planner : {"rrt", "rrt-global", "astar", "arastar"}) {
    Termination t;
    t.time_limit_s = 60;
    const SolveResult r = setup.solve(planner, 7, t, settings);
    ASSERT_TRUE(r.plan.found) << planner << ": " << to_string(r.status);
    auto checker = setup.make_checker();
    const auto problem = plan_problem(r.plan, s, model(), *checker);
    EXPECT_FALSE(problem) << planner << ": " << *problem;
    EXPECT_EQ(r.plan.footprints.size(), r.plan.steps.size() + 1);
    EXPECT_EQ(*r.plan.cost, static_cast<double>(r.plan.steps.size()));
  }
}

TEST(Planners, OneSetupServesManyThreadsAsItServesOne) {
  // The trials of a claim share one SimpleSetup (its obstacle points, swept signs and upper-body
  // boxes): solving on four threads at once must give, seed by seed, the plans of a serial run.
  const scene::Scene s = corridor({}, {box(1.5, 0.0, 0.03, 0.05, 1.6, 0.06), box(2.1, -0.4, 0.1, 0.2, 0.2, 0.2)});
  const SimpleSetup setup(hrp2(), s, model(), direct_legs(), 0.03);
  Termination t;
  t.max_iterations = 400;
  constexpr int kSeeds = 8;
  auto footprints = [&](std::uint64_t seed) {
    std::vector<double> xs;
    for (const scene::Footprint& f : setup.solve("rrt", seed, t).plan.footprints) xs.push_back(f.x), xs.push_back(f.y);
    return xs;
  };
  std::vector<std::vector<double>> serial(kSeeds), parallel(kSeeds);
  for (int i = 0; i < kSeeds; ++i) serial[i] = footprints(i);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int i = k; i < kSeeds; i += 4) parallel[i] = footprints(i);
    });
  for (std::thread& thread : threads) thread.join();
  for (int i = 0; i < kSeeds; ++i) EXPECT_EQ(parallel[i], serial[i]) << "seed " << i;
}

TEST(Planners, AGapNarrowerThanASoleIsRefused) {
  // A hole 1 m long across the corridor (longer than any step) with a gap along x in the middle.
  auto wall = [](double gap) {
    return std::vector<scene::Hole>{{{{1.0, -0.8}, {2.0, -0.8}, {2.0, -gap / 2}, {1.0, -gap / 2}}},
                                    {{{1.0, gap / 2}, {2.0, gap / 2}, {2.0, 0.8}, {1.0, 0.8}}}};
  };
  const TransitionModel& m = model();
  SearchOptions coarse;
  coarse.cell_xy = 0.1;
  coarse.cell_theta_deg = 30;
  PlannerSettings settings;
  settings.search = coarse;
  Termination t;
  t.time_limit_s = 120;
  const scene::Scene narrow = corridor(wall(0.10), {});  // the sole is 14 cm wide
  const SolveResult a = SimpleSetup(hrp2(), narrow, m, direct_legs(), 0.05).solve("astar", 1, t, settings);
  EXPECT_FALSE(a.plan.found);
  EXPECT_EQ(a.status, Status::infeasible);  // the whole lattice searched
  const scene::Scene wide = corridor(wall(0.40), {});
  const SolveResult b = SimpleSetup(hrp2(), wide, m, direct_legs(), 0.05).solve("astar", 1, t, settings);
  EXPECT_TRUE(b.plan.found);
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "footlab_discrete_planner_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(PlanCli, AClosedRoomIsNotFoundAndSaysSo) {
  // The start inside a ring-shaped hole 0.8 m wide: no step leaves the island.
  const fs::path env = scratch("closed.json"), plan = scratch("closed-plan.json");
  fs::remove(plan);
  support::write_file_atomic(env, R"({"bounds": [-2, 2, -2, 2],
    "holes": [[[-1.4, -1.4], [1.4, -1.4], [1.4, 1.4], [-1.4, 1.4], [-1.4, -0.6], [-0.6, -0.6], [-0.6, 0.6], [0.6, 0.6], [0.6, -0.6], [-1.4, -0.6]]],
    "start": {"support": "left", "x": 0, "y": 0.1, "theta_deg": 0}, "goal": {"x": 1.7, "y": 1.7, "radius": 0.2}})");
  // The hole above is not simple (it touches itself along y = -0.6): the error names it.
  const auto bad = testing::run_cli("plan discrete " + env.string() + " -o " + plan.string());
  EXPECT_TRUE(testing::is_one_line_input_error(bad)) << bad.err;
  EXPECT_NE(bad.err.find("holes[0]"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(plan));
  support::write_file_atomic(env, R"({"bounds": [-2, 2, -2, 2],
    "holes": [[[-1.4, -1.4], [1.4, -1.4], [1.4, 1.4], [-1.4, 1.4], [-1.4, -0.6], [-0.6, -0.6], [-0.6, 0.6], [0.6, 0.6], [0.6, -0.6], [-1.4, -0.61]]],
    "start": {"support": "left", "x": 0, "y": 0.1, "theta_deg": 0}, "goal": {"x": 1.7, "y": 1.7, "radius": 0.2}})");
  const auto r = testing::run_cli("plan discrete " + env.string() + " --planner astar --cell-xy 0.1 --cell-theta 30 --json -o " +
                                  plan.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::parse_json(r.out, "stdout");
  EXPECT_FALSE(doc["found"].get<bool>());
  EXPECT_TRUE(doc["cost"].is_null());
  EXPECT_TRUE(fs::exists(plan));
}

TEST(PlanCli, SameSeedSamePlanAtAnyJobs) {
  const std::string env = std::string(FOOTLAB_SOURCE_DIR) + "/examples/bar-5cm.json";
  std::string out[2];
  for (int jobs = 1; jobs <= 2; ++jobs) {
    const auto r = testing::run_cli("plan discrete " + env + " --seed 5 --iterations 3000 --json --jobs " + std::to_string(jobs));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    support::Json doc = support::parse_json(r.out, "stdout");
    doc.erase("time_s");
    out[jobs - 1] = doc.dump();
  }
  EXPECT_EQ(out[0], out[1]);
}

TEST(PlanCli, BadFlagsAndScenesGiveOneLine) {
  const std::string env = std::string(FOOTLAB_SOURCE_DIR) + "/examples/bar-5cm.json";
  for (const std::string args : {"--planner dijkstra", "--collision mesh", "--time-limit 0", "--smooth", "--heuristic manhattan"}) {
    const auto r = testing::run_cli("plan discrete " + env + " " + args);
    EXPECT_TRUE(testing::is_one_line_input_error(r)) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace footlab::planners::discrete

namespace footlab::planners::discrete {
namespace {

// A model of two swing heights (0.10 and 0.20 m) over a few straight and turned steps.
const TransitionModel& swing_model() {
  static const TransitionModel m = [] {
    std::vector<wpg::Placement> steps;
    std::vector<SwingHeights> heights;
    for (double x : {0.1, 0.2, 0.3, 0.35})
      for (double y : {-0.17, -0.22})
        for (double yaw : {0.0, 0.17})
          for (double down : {0.10, 0.20})
            for (double up : {0.10, 0.20}) steps.push_back({x, y, yaw}), heights.push_back({down, up});
    return TransitionModel(std::move(steps), std::move(heights), hrp2().gait.via_z);
  }();
  return m;
}

TEST(SwingModel, FollowersBringDownTheSwingThatWasRaised) {
  const TransitionModel& m = swing_model();
  ASSERT_FALSE(m.single_height());
  for (double h : {0.10, 0.20}) {
    ASSERT_FALSE(m.followers(h).empty());
    for (std::uint32_t i : m.followers(h)) EXPECT_EQ(m.swings[i].down, h);
  }
  EXPECT_TRUE(m.followers(0.15).empty());
  EXPECT_EQ(m.followers(0.10).size() + m.followers(0.20).size(), m.size());
}

TEST(SwingModel, PlansOverACableChainTheirHeightsAndTheirMotionIsClear) {
  // A cable 10 cm above the floor across the corridor: with swings of 0.10 m only nothing
  // crosses it; with 0.20 m the plan must use them, and every step brings down the swing the
  // previous one raised.
  const scene::Scene scene = corridor({}, {scene::Box{{1.5, 0, 0.105}, {0.01, 1.6, 0.01}, 0}});
  const TransitionModel& m = swing_model();
  const SimpleSetup setup(hrp2(), scene, m, LowerLegModel::direct(hrp2(), m, 2), 0.02, 2);
  Termination budget;
  budget.time_limit_s = 60;
  const SolveResult r = setup.solve("rrt", 1, budget);
  ASSERT_TRUE(r.plan.found);
  std::size_t high = 0;
  double raised = m.start_height;
  for (std::size_t k = 0; k < r.plan.steps.size(); ++k) {
    EXPECT_EQ(r.plan.steps[k].swing_height, raised) << "step " << k;
    raised = k + 1 < r.plan.steps.size() ? r.plan.steps[k + 1].swing_height : r.plan.final_swing_height;
    high += r.plan.steps[k].swing_height > 0.15;
  }
  EXPECT_GE(high, 2u);  // both feet cross the cable
  const scene::Plan again = scene::plan_from_json(scene::plan_to_json(r.plan), "round trip");
  EXPECT_EQ(again.final_swing_height, r.plan.final_swing_height);
  for (std::size_t k = 0; k < r.plan.steps.size(); ++k) EXPECT_EQ(again.steps[k].swing_height, r.plan.steps[k].swing_height);
  const auto checker = setup.make_checker();
  EXPECT_FALSE(plan_problem(again, scene, m, *checker).has_value());
  // Lowering the swings keeps a valid plan, and keeps high the ones that cross the cable.
  scene::Plan low = again;
  lower_swings(hrp2(), scene, m, low);
  std::size_t still_high = 0;
  for (std::size_t k = 0; k < low.steps.size(); ++k) {
    EXPECT_LE(low.steps[k].swing_height, again.steps[k].swing_height);
    still_high += low.steps[k].swing_height > 0.15;
  }
  EXPECT_GE(still_high, 2u);
  EXPECT_FALSE(plan_problem(low, scene, m, *checker).has_value());
  // The swing that crosses the cable (from behind it to beyond it) lowered to 0.10 m meets it.
  scene::Plan wrong = again;
  bool lowered = false;
  for (std::size_t k = 1; k < wrong.steps.size() && !lowered; ++k)
    if (wrong.footprints[k - 1].x < 1.5 && wrong.footprints[k + 1].x > 1.5) wrong.steps[k].swing_height = 0.10, lowered = true;
  ASSERT_TRUE(lowered);
  EXPECT_TRUE(plan_problem(wrong, scene, m, *checker).has_value());
}

}  // namespace
}  // namespace footlab::planners::discrete
