// Evaluations of Theorem 4.3.2 (4.55) per second, beside the computation the bound stands in
// for: the true largest displacement of the leg's points between two configurations (inverse
// kinematics of both and the sphere/cylinder sampler with local search).
#include <ctime>
#include <vector>

#include <benchmark/benchmark.h>

#include "bounds/covering.hpp"
#include "bounds/empirical.hpp"

namespace footlab::bounds {
namespace {

Parameters bench_parameters() {
  Parameters p;
  p.lambda_max = 5 * kPi / 6;
  return p;
}

// Inputs spread over the covering's range of offsets.
std::vector<std::array<double, 3>> offsets() {
  std::vector<std::array<double, 3>> v;
  support::Rng rng(42);
  for (int i = 0; i < 4096; ++i) v.push_back({rng.uniform(0, 0.03), rng.uniform(0, 0.015), rng.uniform(0, 0.05)});
  return v;
}

std::vector<Perturbation> perturbations() {
  std::vector<Perturbation> v;
  support::Rng rng(43);
  for (int i = 0; i < 256; ++i) v.push_back(sample_perturbation(bench_parameters(), rng, PerturbationSize{0.02, 0.05, false}));
  return v;
}

// CPU seconds per evaluation of the true displacement (the baseline), measured once (CPU time:
// the machine is shared, and both sides are measured the same way).
double displacement_seconds() {
  static const double seconds = [] {
    const Parameters p = bench_parameters();
    const DisplacementSampler sampler(p);
    const auto inputs = perturbations();
    double sink = 0;
    const std::clock_t t0 = std::clock();
    for (int rep = 0; rep < 4; ++rep)
      for (const auto& s : inputs)
        sink += largest_displacement(sampler, *inverse_kinematics(p, s.from), *inverse_kinematics(p, s.to)).largest;
    benchmark::DoNotOptimize(sink);
    return static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC / (4.0 * inputs.size());
  }();
  return seconds;
}

void BM_HausdorffBound(benchmark::State& state) {
  const LegBoundModel model(bench_parameters(), Variant::proof);
  const auto inputs = offsets();
  std::size_t i = 0;
  const std::clock_t t0 = std::clock();
  for (auto _ : state) {
    const auto& d = inputs[i++ & 4095];
    benchmark::DoNotOptimize(hausdorff_bound_value(model, d[0], d[1], d[2]));
  }
  const double per_eval = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
  state.counters["speedup_vs_displacement"] = displacement_seconds() / per_eval;
}
BENCHMARK(BM_HausdorffBound);

void BM_LegBound(benchmark::State& state) {
  const LegBoundModel model(bench_parameters(), Variant::proof);
  const auto inputs = offsets();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& d = inputs[i++ & 4095];
    benchmark::DoNotOptimize(leg_bound(model, d[0] + d[1], d[2]).bound);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegBound);

// Baseline: the true largest displacement that Theorem 4.3.1 bounds.
void BM_TrueDisplacement(benchmark::State& state) {
  const Parameters p = bench_parameters();
  const DisplacementSampler sampler(p);
  const auto inputs = perturbations();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = inputs[i++ & 255];
    benchmark::DoNotOptimize(
        largest_displacement(sampler, *inverse_kinematics(p, s.from), *inverse_kinematics(p, s.to)).largest);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrueDisplacement);

// One row of Table 4.1: the best grid shape for a budget.
void BM_BestCovering(benchmark::State& state) {
  Parameters p;
  p.lambda_max = 0.96 * kPi;
  const CoveringProblem problem(p, Variant::proof, Convention::full);
  std::int64_t shapes = 0;
  for (auto _ : state) shapes = best_covering(problem, state.range(0)).shapes_evaluated;
  state.counters["shapes_evaluated"] = static_cast<double>(shapes);
}
BENCHMARK(BM_BestCovering)->Arg(1000000)->Arg(100000000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace footlab::bounds
