// The discrete planners (item 7 of issue 14): delta and the mirror symmetry of the checker,
// plans made of model transitions that the direct check finds free, a gap narrower than a sole,
// a closed room, malformed input, and the same plan at any thread count.
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "planners/discrete/simple_setup.hpp"
#include "support/files.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::planners::discrete {
namespace {

namespace fs = std::filesystem;

const robot::Robot& hrp2() { return robot::default_robot(); }

const TransitionModel& model() {
  static const TransitionModel m{default_transition_model(hrp2(), 2)};
  return m;
}

const LowerLegModel& direct_legs() {
  static const LowerLegModel legs = LowerLegModel::direct(hrp2(), model(), 2);
  return legs;
}

// A corridor x in [0, 3], y in [-0.8, 0.8] with the given holes and boxes.
scene::Scene corridor(std::vector<scene::Hole> holes, std::vector<scene::Box> boxes) {
  scene::Scene s;
  s.bounds = {0, 3, -0.8, 0.8};
  s.holes = std::move(holes);
  s.boxes = std::move(boxes);
  s.start = {Side::left, 0.4, 0.1, 0};
  s.goal = {2.6, 0.1, 0.2};
  scene::validate_scene(s, "test scene");
  return s;
}

scene::Box box(double x, double y, double z, double lx, double ly, double lz, double yaw = 0) {
  scene::Box b;
  b.centre = {x, y, z};
  b.size = {lx, ly, lz};
  b.yaw_deg = yaw;
  return b;
}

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
  for (const std::string args : {"--planner dijkstra", "--collision mesh", "--time-limit 0", "--smooth"}) {
    const auto r = testing::run_cli("plan discrete " + env + " " + args);
    EXPECT_TRUE(testing::is_one_line_input_error(r)) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace footlab::planners::discrete
