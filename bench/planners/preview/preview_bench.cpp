// The preview-control generator (Kajita et al. 2003) on a 10-step walk at 5 ms with IK (target
// <= 2 ms), beside the half-step generator of Ch. 4 on the same steps (raw sequence, sampled at
// 5 ms with the same IK): "speedup" is half-step time / preview time.
#include <benchmark/benchmark.h>

#include <time.h>
#include <numbers>

#include "planners/preview/execution.hpp"
#include "planners/preview/generator.hpp"
#include "planners/wpg/smoothing.hpp"
#include "support/cpu_time.hpp"

namespace {

using namespace footlab::planners;

const robot::Robot& R() { return robot::default_robot(); }

std::vector<wpg::Placement> ten_steps() {
  const double d = std::numbers::pi / 180;
  return {{0.2, 0.19, 0},      {0.2, -0.19, 0},      {0.2, 0.19, 0},  {0.2, -0.19, 0},  {0.2, 0.19, 5 * d},
          {0.2, -0.19, 5 * d}, {0.2, 0.19, 5 * d}, {0.2, -0.19, 0}, {0.15, 0.19, 0}, {0.0, -0.19, 0}};
}


void BM_PreviewTenStepWalkWithIK(benchmark::State& state) {
  const preview::PreviewGenerator gen(R());
  const preview::FootstepPlan plan = preview::plan_from_steps(R(), robot::Side::right, ten_steps());
  const auto ours = [&] { benchmark::DoNotOptimize(gen.generate(plan)); };
  const auto half_steps = [&] {
    const wpg::Sequence seq = wpg::make_walk(R(), robot::Side::right, ten_steps());
    benchmark::DoNotOptimize(wpg::sample(R(), seq, R().gait.sample_dt));
  };
  for (auto _ : state) ours();
  const double o = footlab::support::mean_thread_cpu_ns(ours), b = footlab::support::mean_thread_cpu_ns(half_steps);
  state.counters["ours_ns"] = o;
  state.counters["half_step_ns"] = b;
  state.counters["speedup"] = b / o;
  state.counters["samples"] = static_cast<double>(gen.generate(plan).samples.size());
}
BENCHMARK(BM_PreviewTenStepWalkWithIK)->Unit(benchmark::kMicrosecond);

// The gains alone: the DARE by doubling and 320 preview gains.
void BM_PreviewGains(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(preview::PreviewController({0.8, 9.81, 0.005}, {}));
}
BENCHMARK(BM_PreviewGains)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {

// The execution generator (planners/preview/execution.hpp) on ten straight strides of 0.35 m,
// with IK, beside the half-step walk of the same steps in the same run: raw (make_walk and
// sampling at 5 ms with the same IK) and smoothed (§4.2.2 with the kinematic check, then
// sampled). Counters in ns per step of the walk; ratios half-step / execution.
void BM_ExecutionStraightWalkPerStep(benchmark::State& state) {
  wpg::StepsFile steps;
  for (int i = 0; i < 10; ++i) steps.steps.push_back({0.35, i % 2 == 0 ? -0.19 : 0.19, 0});
  const double n = static_cast<double>(steps.steps.size());
  const preview::ExecutionGenerator gen(R());
  const robot::SelfCollision collision(R());
  const auto ours = [&] { benchmark::DoNotOptimize(gen.generate(steps)); };
  const auto raw = [&] {
    const wpg::Sequence seq = wpg::make_walk(R(), steps.first_support, steps.steps);
    benchmark::DoNotOptimize(wpg::sample(R(), seq, R().gait.sample_dt));
  };
  const auto smoothed = [&] {
    wpg::Sequence seq = wpg::make_walk(R(), steps.first_support, steps.steps);
    wpg::smooth(R(), seq, wpg::kinematic_check(R(), collision));
    benchmark::DoNotOptimize(wpg::sample(R(), seq, R().gait.sample_dt));
  };
  for (auto _ : state) ours();
  const double o = footlab::support::mean_thread_cpu_ns(ours), r = footlab::support::mean_thread_cpu_ns(raw),
               s = footlab::support::mean_thread_cpu_ns(smoothed, 1.0);
  state.counters["execution_ns_per_step"] = o / n;
  state.counters["halfstep_raw_ns_per_step"] = r / n;
  state.counters["halfstep_smoothed_ns_per_step"] = s / n;
  state.counters["raw_over_execution"] = r / o;
  state.counters["smoothed_over_execution"] = s / o;
}
BENCHMARK(BM_ExecutionStraightWalkPerStep)->Unit(benchmark::kMillisecond);

}  // namespace
