// The simulation's speed (docs/simulation.md): a 30-step raw walk of the half-step generator
// (the 0.2 m forward steps of the tests) simulated at the model's 1 kHz with each collision
// detector, side by side in the same binary: FCL with its primitive shapes (footlab's default),
// FCL with every shape a mesh (DART's default world) and DART's own detector; each with the
// compliant soles (the default) and with rigid soles (DART's contacts for the feet); and with FCL's
// primitives and the compliant soles open loop (without the stabilizer), its cost. Our target:
// the thread CPU time at most 10 % of the walk's duration ("cpu_share" <= 0.1) on one core.
#include <benchmark/benchmark.h>

#include "planners/simulation/simulator.hpp"
#include "planners/simulation/verdict.hpp"
#include "planners/wpg/sequence.hpp"
#include "support/cpu_time.hpp"

namespace {

using namespace footlab::planners;

const robot::Robot& R() { return robot::default_robot(); }

const simulation::PlannedMotion& thirty_step_walk() {
  static const simulation::PlannedMotion walk = [] {
    std::vector<wpg::Placement> steps;
    for (int i = 0; i < 30; ++i) steps.push_back({0.2, (i % 2 == 0 ? -1.0 : 1.0) * R().gait.via_y, 0});
    const wpg::Sequence seq = wpg::make_walk(R(), robot::Side::left, steps);
    return simulation::planned_motion(R(), wpg::sample(R(), seq, R().gait.sample_dt));
  }();
  return walk;
}

void BM_Simulate30StepWalk(benchmark::State& state) {
  const simulation::SimulationModel model = simulation::load_simulation_model(robot::default_robot_path());
  simulation::SimulationOptions options;
  options.detector = static_cast<simulation::Detector>(state.range(0));
  options.rigid_soles = state.range(1) != 0;
  options.open_loop = state.range(2) != 0;
  options.stop_at_fall = false;  // the whole walk is simulated, whether or not the robot stays up
  const simulation::PlannedMotion& walk = thirty_step_walk();
  double cpu = 0;
  simulation::SimulationTrace trace;
  for (auto _ : state) {
    const double t0 = footlab::support::thread_cpu_seconds();
    trace = simulation::simulate(R(), model, walk, {}, options);
    cpu += footlab::support::thread_cpu_seconds() - t0;
  }
  const double per_run = cpu / static_cast<double>(state.iterations());
  const simulation::SimulationVerdict v = simulation::judge(R(), trace);
  state.SetLabel(simulation::to_string(options.detector) + (options.rigid_soles ? ", rigid soles" : ", compliant soles") +
                 (options.open_loop ? ", open loop" : ", stabilized") + (v.passed() ? ", passed" : ", failed: " + v.reasons.front()));
  state.counters["walk_s"] = walk.duration();
  state.counters["simulated_s"] = trace.simulated_seconds;  // settling and the held posture included
  state.counters["cpu_s"] = per_run;
  state.counters["cpu_share"] = per_run / trace.simulated_seconds;
  state.counters["us_per_step"] = 1e6 * per_run / static_cast<double>(trace.steps);
}
BENCHMARK(BM_Simulate30StepWalk)
    ->ArgsProduct({{static_cast<int>(simulation::Detector::fcl), static_cast<int>(simulation::Detector::fcl_mesh),
                    static_cast<int>(simulation::Detector::dart)},
                   {0, 1},
                   {0}})
    ->Args({static_cast<int>(simulation::Detector::fcl), 0, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
