// The continuous planner's costs on the reconstructed room (examples/room.json): one validity
// check with and without the sample cache of §6.8 (the no-cache run is the baseline of the
// cache's ratio) and beside the search of 48 fixed points that the rows replaced, phase 1 with RRT-Connect over the 8 random goals of ch6-planners × 10 runs
// (target: median <= 20 ms, 100 % success), phases 2 + 3 per step (Algorithm 4 and the
// smoothing, target <= 50 ms), and the side-by-side of item 7: the whole continuous planner
// (phases 1 + 2) beside the discrete planner of Ch. 5 (RRT variant, swept-volume approximation
// at the obstacle points) on the same goals — time, steps, success.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>

#include "planners/continuous/online.hpp"
#include "planners/continuous/room_goals.hpp"
#include "planners/discrete/simple_setup.hpp"
#include "support/rng.hpp"
#include "support/text.hpp"

namespace footlab::planners::continuous {
namespace {

constexpr std::size_t kRunsPerGoal = 10;
constexpr double kBudget = 10;  // s per run

struct Room {
  const ContinuousModel& model = default_continuous_model();
  scene::Scene scene = scene::read_scene(examples_dir() / "room.json");
  Checkers checkers{model, obstacles_of(scene)};
  std::vector<RoomGoal> goals = random_goals(checkers, scene, 8, 20130701);
  // The room with goal g's start and goal disk (the discrete planner and plan_continuous read them there).
  std::vector<scene::Scene> goal_scenes = [this] {
    std::vector<scene::Scene> out;
    for (const RoomGoal& g : goals) {
      scene::Scene s = scene;
      s.start = to_scene(g.start);
      s.goal = {g.goal.centre.x, g.goal.centre.y, g.goal.radius};
      out.push_back(s);
    }
    return out;
  }();
};
Room& room() {
  static Room r;
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}
double mean(const std::vector<double>& v) { return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

// Consecutive configurations along random segments, as a planner's motion checks visit them.
std::vector<PhiConfig> segment_configs(std::size_t n) {
  support::Rng rng(5);
  std::vector<PhiConfig> out;
  while (out.size() < n) {
    const double d = room().model.phi.delta_max;
    const PhiConfig a{{rng.uniform(0.3, 3.7), rng.uniform(0.3, 3.7)}, rng.uniform(-M_PI, M_PI), rng.uniform(-d, d)};
    const PhiConfig b{{a.c.x + rng.uniform(-0.3, 0.3), a.c.y + rng.uniform(-0.3, 0.3)}, a.theta + rng.uniform(-0.3, 0.3), a.delta};
    for (int i = 0; i <= 20; ++i) out.push_back({a.c + (i / 20.0) * (b.c - a.c), a.theta + i / 20.0 * (b.theta - a.theta), a.delta});
  }
  return out;
}

void validity(benchmark::State& state, bool cache) {
  ValidityOptions o;
  o.margin = room().model.planning_margin;
  o.cache_size = cache ? 4 : 0;
  const Validity v(room().model, obstacles_of(room().scene), o);
  const std::vector<PhiConfig> configs = segment_configs(4200);
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    valid += v.valid(configs[i]);
    i = (i + 1) % configs.size();
  }
  state.counters["valid_fraction"] = static_cast<double>(valid) / state.iterations();
  state.counters["cache_hits_per_check"] = static_cast<double>(v.stats().cache_hits) / v.stats().checks;
}
void BM_ValidityNoCache(benchmark::State& state) { validity(state, false); }
void BM_ValidityWithCache(benchmark::State& state) { validity(state, true); }
BENCHMARK(BM_ValidityNoCache);
BENCHMARK(BM_ValidityWithCache);

// The lower-box search before the rows, as the baseline of their ratio: the upper box, then the
// 48 fixed candidate poses of each part (Validity::candidates), on the same configurations.
void BM_ValidityPointsBaseline(benchmark::State& state) {
  ValidityOptions o;
  o.margin = room().model.planning_margin;
  o.cache_size = 0;
  const Validity v(room().model, obstacles_of(room().scene), o);
  const auto part_free = [&v](const PhiConfig& c, Part part) {
    for (const FootPose& f : v.candidates(c, part))
      if (v.lower_box_free(f)) return true;
    return false;
  };
  const std::vector<PhiConfig> configs = segment_configs(4200);
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const PhiConfig& c = configs[i];
    valid += v.upper_box_free(c) && part_free(c, Part::left) && part_free(c, Part::right);
    i = (i + 1) % configs.size();
  }
  state.counters["valid_fraction"] = static_cast<double>(valid) / state.iterations();
}
BENCHMARK(BM_ValidityPointsBaseline);

// One iteration: every goal kRunsPerGoal times (OMPL's one generator, seeded once, runs on).
// Counters: the median, mean and worst phase-1 time (ms) and the success rate; g<i>_median_ms per goal.
void BM_PhaseOneRoomRrtConnect(benchmark::State& state) {
  seed_ompl(1);
  for (auto _ : state) {
    std::vector<double> all;
    std::size_t solved = 0;
    for (std::size_t g = 0; g < room().goals.size(); ++g) {
      const RoomGoal& goal = room().goals[g];
      std::vector<double> times;
      for (std::size_t run = 0; run < kRunsPerGoal; ++run) {
        PhaseOneOptions o;
        o.time_limit = kBudget;
        o.orient = false;  // phase 1 alone
        const PhaseOneResult r = plan_phase_one(room().checkers.planning, goal.start_config, goal.goal, o);
        solved += r.found;
        times.push_back(1e3 * r.time_s);
      }
      state.counters[support::numbered("g", g + 1) + "_median_ms"] = median(times);
      all.insert(all.end(), times.begin(), times.end());
    }
    state.counters["median_ms"] = median(all);
    state.counters["mean_ms"] = mean(all);
    state.counters["worst_ms"] = *std::max_element(all.begin(), all.end());
    state.counters["success"] = static_cast<double>(solved) / all.size();
  }
}
BENCHMARK(BM_PhaseOneRoomRrtConnect)->Iterations(1)->Unit(benchmark::kMillisecond);

// The builder thread alone (the executor never waits) on goal 1's simplified RRT-Connect path.
void BM_PhasesTwoThreePerStep(benchmark::State& state) {
  const robot::Robot raw = raw_step_robot(robot::default_robot(), room().model);
  const robot::SelfCollision self(raw);
  const scene::RobotBoxCollision boxes(raw, room().scene);
  const wpg::TrajectoryCheck check = body_check(raw, self, boxes);
  seed_ompl(1);
  const RoomGoal& goal = room().goals[0];
  PhaseOneOptions o;
  o.time_limit = kBudget;
  o.simplify = true;
  const PhaseOneResult p = plan_phase_one(room().checkers.planning, goal.start_config, goal.goal, o);
  if (!p.found) {
    state.SkipWithError("phase 1 failed");
    return;
  }
  const PathFunction path(room().model, p.path);
  OnlineOptions opt;
  opt.playback_speed = 1e9;
  std::vector<double> build;
  double steps = 0;
  for (auto _ : state) {
    const OnlineResult r = run_online(raw, room().checkers.construction, path, goal.goal, goal.start, check, opt);
    steps += static_cast<double>(r.steps.size());
    for (const OnlineStep& s : r.steps) build.push_back(1e3 * s.build_s);
  }
  state.counters["steps"] = steps / state.iterations();
  state.counters["median_ms_per_step"] = median(build);
  state.counters["mean_ms_per_step"] = mean(build);
  state.counters["worst_ms_per_step"] = *std::max_element(build.begin(), build.end());
}
BENCHMARK(BM_PhasesTwoThreePerStep)->Iterations(2)->Unit(benchmark::kMillisecond);

// Item 7's table: counters median/mean time (ms) to a plan of steps, success, median and mean
// steps of the successful runs, over the 8 goals × kRunsPerGoal runs.
struct Tally {
  std::vector<double> times, steps;
  std::size_t runs = 0;
  void add(bool found, double time_s, std::size_t n) {
    ++runs;
    times.push_back(1e3 * time_s);
    if (found) steps.push_back(static_cast<double>(n));
  }
  void report(benchmark::State& state) const {
    state.counters["median_ms"] = median(times);
    state.counters["mean_ms"] = mean(times);
    state.counters["success"] = static_cast<double>(steps.size()) / runs;
    state.counters["median_steps"] = median(steps);
    state.counters["mean_steps"] = mean(steps);
  }
};

// Phases 1 (simplified, turned along the motion) + 2: the footsteps, as ch6-planners makes them.
void BM_RoomContinuous(benchmark::State& state) {
  seed_ompl(1);
  for (auto _ : state) {
    Tally t;
    for (const scene::Scene& s : room().goal_scenes)
      for (std::size_t run = 0; run < kRunsPerGoal; ++run) {
        ContinuousOptions o;
        o.phase_one.time_limit = kBudget;
        o.phase_one.simplify = true;
        const ContinuousResult r = plan_continuous(room().checkers, s, o);
        t.add(r.plan.found, r.plan.time_s, r.plan.steps.size());
      }
    t.report(state);
  }
}
BENCHMARK(BM_RoomContinuous)->Iterations(1)->Unit(benchmark::kMillisecond);

// The discrete planner of Ch. 5 as `footlab plan discrete ENV.json --planner rrt --swept SWEPT.bin`
// runs it (default stop rule), with swept volumes built in-process with the coarse budget.
void BM_RoomDiscreteRrt(benchmark::State& state) {
  namespace discrete = planners::discrete;
  const robot::Robot& robot = robot::default_robot();
  discrete::SweptBuildOptions b;
  b.coarse = true;
  b.meshes = false;  // the point mode does not use them
  b.jobs = 2;
  const auto volumes = std::make_shared<const discrete::SweptVolumes>(
      discrete::SweptVolumes::build(robot, discrete::default_transition_model(robot, 2), b));
  std::vector<std::unique_ptr<discrete::SimpleSetup>> setups;
  for (const scene::Scene& s : room().goal_scenes)
    setups.push_back(std::make_unique<discrete::SimpleSetup>(robot, s, discrete::model_of(*volumes),
                                                             discrete::LowerLegModel::approximate(volumes), 0.1, 1));
  for (auto _ : state) {
    Tally t;
    for (const auto& setup : setups)
      for (std::size_t run = 0; run < kRunsPerGoal; ++run) {
        discrete::Termination term;
        term.time_limit_s = kBudget;
        const discrete::SolveResult r = setup->solve("rrt", support::derive_seed(20130701, run), term);
        t.add(r.plan.found, r.plan.time_s, r.plan.steps.size());
      }
    t.report(state);
  }
}
BENCHMARK(BM_RoomDiscreteRrt)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace footlab::planners::continuous
