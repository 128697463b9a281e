// f_sigma of an isolated step (target <= 1 ms) and the compiled feasibility query (target <=
// 50 ns) with its ratio to f_sigma, measured side by side in this binary; the worst boundary of
// the verified steering mechanism (its whole f_sigma budget spent) beside them.
#include <benchmark/benchmark.h>

#include <time.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "planners/approx/accuracy.hpp"
#include "planners/approx/approximator.hpp"
#include "planners/approx/format.hpp"
#include "planners/feasibility/build.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "planners/feasibility/steer.hpp"
#include "support/cpu_time.hpp"

namespace {

using namespace footlab::planners;

const feasibility::StepEvaluator& E() {
  static const feasibility::StepEvaluator e(robot::default_robot());
  return e;
}


const std::vector<double>& points() {
  static const std::vector<double> p = approx::uniform_points(feasibility::parameter_box(), 4096, 11);
  return p;
}

void BM_FSigmaIsolatedStep(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(E().evaluate(feasibility::step_of(&points()[4 * (i++ & 4095)])));
  }
}
BENCHMARK(BM_FSigmaIsolatedStep)->Unit(benchmark::kMicrosecond);

// The query of an approximation beside f_sigma: CPU ns per query, f_sigma's, their ratio.
void measure_query(benchmark::State& state, const approx::CompiledApproximation& f) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.evaluate(&points()[4 * (i++ & 4095)]));
  std::size_t k = 0;
  double sink = 0;
  const double query = footlab::support::mean_thread_cpu_ns([&] { sink += f.evaluate(&points()[4 * (k++ & 4095)]); });
  const double f_sigma = footlab::support::mean_thread_cpu_ns([&] { sink += E().evaluate(feasibility::step_of(&points()[4 * (k++ & 4095)])).f_sigma; });
  benchmark::DoNotOptimize(sink);
  state.counters["query_ns"] = query;
  state.counters["f_sigma_ns"] = f_sigma;
  state.counters["ratio"] = f_sigma / query;
  state.counters["depth"] = static_cast<double>(f.depth());
  state.counters["leaves"] = static_cast<double>(f.data().leaf_count());
}

// The approximation of a 5,000-sample build of each target (the query's cost depends on the
// tree's depth, which grows slowly with the samples: see feasibility-speedup for the full-scale
// one): 0 margin (one affine fit a leaf), 1 terms (four, the min at query time), 2 sign.
void BM_FeasibilityQuery(benchmark::State& state) {
  static const feasibility::BuildTarget targets[] = {feasibility::BuildTarget::margin, feasibility::BuildTarget::terms,
                                                     feasibility::BuildTarget::sign};
  static std::unique_ptr<feasibility::BuildResult> built[3];
  const auto t = static_cast<std::size_t>(state.range(0));
  if (!built[t]) {
    feasibility::BuildOptions o;
    o.samples = 5000;
    o.jobs = 2;
    o.progress = false;
    o.target = targets[t];
    built[t] = std::make_unique<feasibility::BuildResult>(feasibility::build_approximation(E(), o));
  }
  state.SetLabel(feasibility::to_string(targets[t]));
  measure_query(state, built[t]->approximation);
}
BENCHMARK(BM_FeasibilityQuery)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kNanosecond);

// The approximations named by FOOTLAB_BENCH_FEAS (FEAS.bin paths separated by ':'), e.g. the
// full-scale builds of two targets, side by side: BM_FeasibilityQueryFile/<path>.
const int kQueryFiles = [] {
  const char* list = std::getenv("FOOTLAB_BENCH_FEAS");
  for (std::string rest = list ? list : ""; !rest.empty();) {
    const std::size_t colon = rest.find(':');
    const std::string path = rest.substr(0, colon);
    rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    if (path.empty()) continue;
    benchmark::RegisterBenchmark(("BM_FeasibilityQueryFile/" + path).c_str(), [path](benchmark::State& state) {
      static std::map<std::string, std::unique_ptr<approx::CompiledApproximation>> loaded;
      auto& f = loaded[path];
      if (!f) f = std::make_unique<approx::CompiledApproximation>(approx::load(path));
      measure_query(state, *f);
    })->Unit(benchmark::kNanosecond);
  }
  return 0;
}();

// A narrow stance (0.165 m) with the left foot turned in by 20-39.5 degrees from the start
// posture: the feet interpenetrate, every step infeasible by f_sigma.
std::vector<feasibility::Request> turned_narrow_requests() {
  std::vector<feasibility::Request> r;
  for (int k = 0; k < 40; ++k) r.push_back({0.0, 0.165, -(20 + 0.5 * k) * 3.141592653589793 / 180});
  return r;
}

void BM_FSigmaTurnedNarrowStep(benchmark::State& state) {
  const std::vector<feasibility::Request> q = turned_narrow_requests();
  std::size_t i = 0;
  for (auto _ : state) {
    const feasibility::Request& r = q[i++ % q.size()];
    benchmark::DoNotOptimize(E().evaluate({{0, 0.19, 0}, {r.x, r.y, r.yaw}}));
  }
}
BENCHMARK(BM_FSigmaTurnedNarrowStep)->Unit(benchmark::kMicrosecond);

// One 0.8 s period of those 40 requests, all judged feasible by an approximation of the
// constant +1: the verified mechanism spends its whole budget (8 evaluations) at the boundary
// and stands. The time per iteration is that of the worst boundary.
void BM_SteerWorstBoundary(benchmark::State& state) {
  static const approx::CompiledApproximation permissive = [] {
    approx::Approximator a(feasibility::parameter_box(), [](const double*) { return 1.0; }, approx::Basis::affine(4),
                           approx::Parameters{});
    a.run_until(40);
    return approx::compile(a, approx::Provenance{"+1"});
  }();
  feasibility::Stream stream;
  stream.requests = turned_narrow_requests();
  std::size_t evaluations = 0, steps = 0;
  for (auto _ : state) {
    const feasibility::SteerResult r = feasibility::steer(permissive, E(), stream, feasibility::SteerOptions{});
    evaluations = r.verification.max_evaluations, steps = r.steps.size();
  }
  state.counters["f_sigma_per_boundary"] = static_cast<double>(evaluations);
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_SteerWorstBoundary)->Unit(benchmark::kMillisecond);

}  // namespace
