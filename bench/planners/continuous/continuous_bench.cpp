// The continuous planner's costs on the reconstructed room (examples/room.json): one validity
// check with and without the sample cache of §6.8 (the no-cache run is the baseline of the
// cache's ratio), phase 1 with RRT-Connect over the 8 random goals of ch6-planners (target
// <= 20 ms median), and phases 2 + 3 per step (Algorithm 4 and the smoothing, target <= 50 ms).
#include <benchmark/benchmark.h>

#include <algorithm>

#include "planners/continuous/online.hpp"
#include "planners/continuous/room_goals.hpp"
#include "support/rng.hpp"

namespace footlab::planners::continuous {
namespace {

struct Room {
  const ContinuousModel& model = default_continuous_model();
  scene::Scene scene = scene::read_scene(examples_dir() / "room.json");
  Checkers checkers{model, obstacles_of(scene)};
  std::vector<RoomGoal> goals = random_goals(checkers, scene, 8, 20130701);
};
Room& room() {
  static Room r;
  return r;
}

// Consecutive configurations along random segments, as a planner's motion checks visit them.
std::vector<PhiConfig> segment_configs(std::size_t n) {
  support::Rng rng(5);
  std::vector<PhiConfig> out;
  while (out.size() < n) {
    const PhiConfig a{{rng.uniform(0.3, 3.7), rng.uniform(0.3, 3.7)}, rng.uniform(-M_PI, M_PI), rng.uniform(-0.5, 0.5)};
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

void BM_PhaseOneRoomRrtConnect(benchmark::State& state) {
  seed_ompl(1);
  std::size_t g = 0, solved = 0, runs = 0;
  for (auto _ : state) {
    const RoomGoal& goal = room().goals[g];
    PhaseOneOptions o;
    o.time_limit = 10;
    solved += plan_phase_one(room().checkers.planning, goal.start_config, goal.goal, o).found;
    ++runs;
    g = (g + 1) % room().goals.size();
  }
  state.counters["success"] = static_cast<double>(solved) / runs;
}
BENCHMARK(BM_PhaseOneRoomRrtConnect)->Iterations(80)->Repetitions(1)->Unit(benchmark::kMillisecond);

void BM_PhasesTwoThreePerStep(benchmark::State& state) {
  const robot::Robot raw = raw_step_robot(robot::default_robot(), room().model);
  const robot::SelfCollision self(raw);
  const scene::RobotBoxCollision boxes(raw, room().scene);
  const wpg::TrajectoryCheck check = body_check(raw, self, boxes);
  seed_ompl(1);
  const RoomGoal& goal = room().goals[0];
  PhaseOneOptions o;
  o.time_limit = 10;
  const PhaseOneResult p = plan_phase_one(room().checkers.planning, goal.start_config, goal.goal, o);
  if (!p.found) {
    state.SkipWithError("phase 1 failed");
    return;
  }
  const PathFunction path(room().model, p.path);
  OnlineOptions opt;
  opt.playback_speed = 1e9;  // measure the builder alone
  double steps = 0, build = 0, worst = 0;
  for (auto _ : state) {
    const OnlineResult r = run_online(raw, room().checkers.construction, path, goal.goal, goal.start, check, opt);
    steps += static_cast<double>(r.steps.size());
    for (const OnlineStep& s : r.steps) build += s.build_s, worst = std::max(worst, s.build_s);
  }
  state.counters["steps"] = steps / state.iterations();
  state.counters["mean_ms_per_step"] = 1e3 * build / steps;
  state.counters["worst_ms_per_step"] = 1e3 * worst;
}
BENCHMARK(BM_PhasesTwoThreePerStep)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace footlab::planners::continuous
