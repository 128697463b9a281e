// Benchmarks of the discrete planners (issue 14, item 6), each beside its baselines in the same
// binary: planning on the reconstructed Setup 2 with the RRT variant (swept-volume approximation
// at the obstacle points), median time to a first solution over 100 seeds, beside A* and ARA* on
// the same scene; A* and ARA* with the thesis's Euclidean heuristic beside the distance field on
// Setups 1 and 2 and the room, within a budget of expansions, and the field's build time on the
// room beside one A* expansion; and the smoothing of a 30-step plan with obstacle checks beside
// the kinematic checks alone.
//
// The swept volumes are built in-process with the coarse budget of SweptBuildOptions (about a
// second per core), since a full build takes minutes; the planners read them the same way.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>

#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/simple_setup.hpp"
#include "support/rng.hpp"

namespace {

using namespace footlab::planners;

const robot::Robot& R() { return robot::default_robot(); }

std::shared_ptr<const discrete::SweptVolumes> volumes() {
  static const auto v = [] {
    discrete::SweptBuildOptions o;
    o.coarse = true;
    o.meshes = false;  // the point mode does not use them
    o.jobs = 2;
    return std::make_shared<const discrete::SweptVolumes>(
        discrete::SweptVolumes::build(R(), discrete::default_transition_model(R(), 2), o));
  }();
  return v;
}

const scene::Scene& setup2() {
  static const scene::Scene s = scene::read_scene(scene::example_path("setup2-local-minimum.json"));
  return s;
}

const discrete::SimpleSetup& planning() {
  static const discrete::SimpleSetup s(R(), setup2(), discrete::model_of(*volumes()),
                                       discrete::LowerLegModel::approximate(volumes()), 0.1, 2);
  return s;
}

// The RRT variants stop at their first goal-reaching state (time to a solution); A* keeps its
// stop bound, ARA* runs its inflations.
discrete::PlannerSettings first_solution() {
  discrete::PlannerSettings s;
  s.path_factor = 1e9;
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

// One iteration: `seeds` runs of `planner` on Setup 2; counters: median and mean time (ms),
// success rate, median collision checks, and for ARA* the median time to its first solution.
void plan_setup2(benchmark::State& state, const std::string& planner, std::size_t seeds, double budget_s) {
  const discrete::SimpleSetup& setup = planning();
  for (auto _ : state) {
    std::vector<double> times, checks, first;
    std::size_t found = 0;
    for (std::size_t i = 0; i < seeds; ++i) {
      discrete::Termination t;
      t.time_limit_s = budget_s;
      const discrete::SolveResult r = setup.solve(planner, footlab::support::derive_seed(20130701, i), t, first_solution());
      times.push_back(1e3 * r.plan.time_s);
      checks.push_back(static_cast<double>(r.plan.collision_checks));
      found += r.plan.found;
      if (!r.anytime.empty()) first.push_back(1e3 * r.anytime.front().time_s);
      benchmark::DoNotOptimize(r.plan.steps.data());
    }
    state.counters["median_ms"] = median(times);
    state.counters["mean_ms"] = std::accumulate(times.begin(), times.end(), 0.0) / times.size();
    state.counters["success_rate"] = static_cast<double>(found) / seeds;
    state.counters["median_checks"] = median(checks);
    if (!first.empty()) state.counters["median_first_solution_ms"] = median(first);
  }
}

void BM_PlanSetup2_Rrt(benchmark::State& state) { plan_setup2(state, "rrt", 100, 10); }
void BM_PlanSetup2_RrtGlobal(benchmark::State& state) { plan_setup2(state, "rrt-global", 100, 10); }
void BM_PlanSetup2_AStar(benchmark::State& state) { plan_setup2(state, "astar", 1, 10); }
void BM_PlanSetup2_AraStar(benchmark::State& state) { plan_setup2(state, "arastar", 1, 10); }
BENCHMARK(BM_PlanSetup2_Rrt)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanSetup2_RrtGlobal)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanSetup2_AStar)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanSetup2_AraStar)->Iterations(1)->Unit(benchmark::kMillisecond);

// A* or ARA* with `heuristic` on `scene` within 100,000 expansions; counters: found, steps (of
// the first and of the final plan), expansions, CPU time to the first and to the final plan (ms,
// the solving thread's), and the field's build (ms, counted in the first plan's time).
void search(benchmark::State& state, const char* example, const std::string& planner, discrete::Heuristic heuristic) {
  const scene::Scene scene = scene::read_scene(scene::example_path(example));
  for (auto _ : state) {
    const discrete::SimpleSetup setup(R(), scene, discrete::model_of(*volumes()), discrete::LowerLegModel::approximate(volumes()),
                                      0.1, 1);
    double field_s = 0;
    if (heuristic == discrete::Heuristic::distance_field) setup.distance_field(&field_s);
    discrete::Termination t;
    t.max_iterations = 100000;
    t.thread_cpu_clock = true;
    discrete::PlannerSettings settings;
    settings.search.heuristic = heuristic;
    const discrete::SolveResult r = setup.solve(planner, 20130701, t, settings);
    const double first_s = r.anytime.empty() ? r.plan.time_s : r.anytime.front().time_s;
    state.counters["found"] = r.plan.found;
    state.counters["steps"] = static_cast<double>(r.plan.steps.size());
    state.counters["first_steps"] = r.anytime.empty() ? static_cast<double>(r.plan.steps.size()) : r.anytime.front().cost;
    state.counters["expansions"] = static_cast<double>(r.iterations);
    state.counters["first_cpu_ms"] = 1e3 * (first_s + field_s);
    state.counters["cpu_ms"] = 1e3 * (r.plan.time_s + field_s);
    state.counters["field_ms"] = 1e3 * field_s;
  }
}

void BM_Search(benchmark::State& state, const char* example, const char* planner, discrete::Heuristic heuristic) {
  search(state, example, planner, heuristic);
}
constexpr auto kEuclidean = discrete::Heuristic::euclidean;
constexpr auto kField = discrete::Heuristic::distance_field;
BENCHMARK_CAPTURE(BM_Search, setup1_astar_euclidean, "setup1-bedroom.json", "astar", kEuclidean)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, setup1_astar_field, "setup1-bedroom.json", "astar", kField)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, setup1_arastar_euclidean, "setup1-bedroom.json", "arastar", kEuclidean)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, setup1_arastar_field, "setup1-bedroom.json", "arastar", kField)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, setup2_astar_euclidean, "setup2-local-minimum.json", "astar", kEuclidean)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, setup2_astar_field, "setup2-local-minimum.json", "astar", kField)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, setup2_arastar_euclidean, "setup2-local-minimum.json", "arastar", kEuclidean)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, setup2_arastar_field, "setup2-local-minimum.json", "arastar", kField)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, room_astar_euclidean, "room.json", "astar", kEuclidean)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, room_astar_field, "room.json", "astar", kField)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, room_arastar_euclidean, "room.json", "arastar", kEuclidean)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, room_arastar_field, "room.json", "arastar", kField)->Iterations(1)->Unit(benchmark::kMillisecond);

const scene::Scene& room() {
  static const scene::Scene s = scene::read_scene(scene::example_path("room.json"));
  return s;
}

// The distance field of the room (once per scene and goal), and as its baseline one A*
// expansion on the room (265 transitions checked, measured as a 200-expansion budget).
void BM_DistanceField_Room(benchmark::State& state) {
  const discrete::TransitionModel model = discrete::model_of(*volumes());
  std::size_t corners = 0, blocked = 0;
  for (auto _ : state) {
    const discrete::DistanceField field(room(), R(), model);
    corners = field.corners();
    blocked = field.blocked_cells();
    benchmark::DoNotOptimize(field.cell_distance(1, 1));
  }
  state.counters["corners"] = static_cast<double>(corners);
  state.counters["blocked_cells"] = static_cast<double>(blocked);
}
void BM_AStarExpansions_Room(benchmark::State& state) {
  const discrete::SimpleSetup setup(R(), room(), discrete::model_of(*volumes()), discrete::LowerLegModel::approximate(volumes()), 0.1, 1);
  for (auto _ : state) {
    discrete::Termination t;
    t.max_iterations = 200;
    benchmark::DoNotOptimize(setup.solve("astar", 1, t).iterations);
  }
  state.SetItemsProcessed(state.iterations() * 200);
}
BENCHMARK(BM_DistanceField_Room)->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_AStarExpansions_Room)->Unit(benchmark::kMillisecond)->MinTime(2);

// A 30-step plan: walking forward and turning along Setup 1's free floor is scene-dependent, so
// we take the straight walk of 30 transitions (0.2 m forward) in a corridor with boxes beside it.
scene::Plan thirty_steps(const scene::Scene& scene) {
  scene::Plan p;
  p.found = true;
  p.first_support = scene.start.foot;
  for (int k = 0; k < 30; ++k) p.steps.push_back({0.2, k % 2 == 0 ? -0.19 : 0.19, 0});
  p.footprints = scene::footprints_of(scene.start, p.steps);
  return p;
}

const scene::Scene& corridor() {
  static const scene::Scene s = [] {
    scene::Scene c;
    c.bounds = {-0.5, 7.0, -1.0, 1.0};
    for (double x = 0.5; x < 6.5; x += 1.0) {
      scene::Box b;
      b.centre = {x, 0.55, 0.1};
      b.size = {0.2, 0.2, 0.2};
      c.boxes.push_back(b);
    }
    c.holes.push_back({{{1.0, -0.9}, {3.0, -0.9}, {3.0, -0.5}, {1.0, -0.5}}});
    c.start = {robot::Side::left, 0, 0.1, 0};
    c.goal = {6.2, 0, 0.3};
    scene::validate_scene(c, "corridor");
    return c;
  }();
  return s;
}

void BM_Smooth30Steps(benchmark::State& state) {
  const scene::Plan plan = thirty_steps(corridor());
  double smoothing_s = 0, execution_s = 0;
  for (auto _ : state) {
    wpg::Sequence seq = discrete::plan_walk(R(), plan);
    const discrete::PlanSmoothing s = discrete::smooth_plan(R(), corridor(), seq);
    smoothing_s = s.smoothing_time_s;
    execution_s = s.smoothed_duration_s;
  }
  state.counters["smoothing_s"] = smoothing_s;
  state.counters["execution_s"] = execution_s;
}
// Baseline: the same smoothing with the kinematic checks of wpg alone (no scene).
void BM_Smooth30Steps_KinematicOnly(benchmark::State& state) {
  const scene::Plan plan = thirty_steps(corridor());
  const robot::SelfCollision self(R());
  for (auto _ : state) {
    wpg::Sequence seq = discrete::plan_walk(R(), plan);
    benchmark::DoNotOptimize(wpg::smooth(R(), seq, wpg::kinematic_check(R(), self)).smoothed_duration);
  }
}
BENCHMARK(BM_Smooth30Steps)->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_Smooth30Steps_KinematicOnly)->Unit(benchmark::kMillisecond)->MinTime(2);

}  // namespace
