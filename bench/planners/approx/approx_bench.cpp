// Point queries of the compiled evaluator (3D) beside direct evaluation of the function it
// approximates: a muparser expression, and the swept-cube distance of Fig. 3.3.
#include <chrono>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "planners/approx/accuracy.hpp"
#include "planners/approx/compiled.hpp"
#include "planners/approx/expression.hpp"
#include "planners/approx/swept_cube.hpp"
#include "planners/approx/test_functions.hpp"
#include "bench/query_timing.hpp"

using namespace footlab::planners::approx;

namespace {

constexpr std::size_t kPoints = 1 << 14;
const char* const kExpression = "0.6 - sqrt(x1^2 + x2^2 + x3^2)";

const std::vector<double>& query_points() {
  static const std::vector<double> pts = uniform_points(test_function("cube-3d", "bench").box, kPoints, 12345);
  return pts;
}

const CompiledApproximation& approximation(const std::string& which) {
  static std::map<std::string, std::unique_ptr<CompiledApproximation>> cache;
  auto& slot = cache[which];
  if (!slot) {
    Parameters p;
    p.seed = 1;
    p.variant = SamplingVariant::spill;
    const TestFunction& sc = test_function("swept-cube-3d", "bench");
    Function f = which == "swept-cube" ? sc.function : expression_function(kExpression, 3, "bench");
    if (which == "swept-cube") p.positive_probability = sc.positive_probability;
    Approximator a(sc.box, f, Basis::affine(3), p);
    a.run_until(which == "swept-cube" ? 100000 : 30000);
    slot = std::make_unique<CompiledApproximation>(compile(a, Provenance{which}));
  }
  return *slot;
}

// The query points as the timing helpers index them: point i is the address of its 3 coordinates.
struct QueryPoints {
  const std::vector<double>& flat = query_points();
  std::size_t size() const { return flat.size() / 3; }
  const double* operator[](std::size_t i) const { return &flat[3 * i]; }
};

void BM_CompiledSweptCube(benchmark::State& state) {
  const CompiledApproximation& c = approximation("swept-cube");
  footlab::bench::run_queries(state, QueryPoints{}, [&](const double* x) { return c.evaluate(x); });
  state.counters["leaves"] = static_cast<double>(c.data().leaf_count());
  state.counters["depth"] = static_cast<double>(c.depth());
}
BENCHMARK(BM_CompiledSweptCube);

void BM_DirectSweptCube(benchmark::State& state) {
  const SweptCube s = SweptCube::figure_3_3();
  footlab::bench::run_queries(state, QueryPoints{}, [&](const double* x) { return s(x); });
  state.counters["poses"] = static_cast<double>(s.poses.size());
}
BENCHMARK(BM_DirectSweptCube);

void BM_CompiledExpression(benchmark::State& state) {
  const CompiledApproximation& c = approximation("expression");
  footlab::bench::run_queries(state, QueryPoints{}, [&](const double* x) { return c.evaluate(x); });
  state.counters["leaves"] = static_cast<double>(c.data().leaf_count());
}
BENCHMARK(BM_CompiledExpression);

void BM_DirectExpression(benchmark::State& state) {
  const Function f = expression_function(kExpression, 3, "bench");
  footlab::bench::run_queries(state, QueryPoints{}, [&](const double* x) { return f(x); });
}
BENCHMARK(BM_DirectExpression);

// Both sides timed back to back in one run; the ratio is direct time / compiled time.
void BM_SpeedRatios(benchmark::State& state) {
  const CompiledApproximation& sc = approximation("swept-cube");
  const CompiledApproximation& ex = approximation("expression");
  const SweptCube direct = SweptCube::figure_3_3();
  const Function f = expression_function(kExpression, 3, "bench");
  double compiled_sc = 0, direct_sc = 0, compiled_ex = 0, direct_ex = 0;
  for (auto _ : state) {
    compiled_sc = footlab::bench::ns_per_query(QueryPoints{}, [&](const double* x) { return sc.evaluate(x); }, 2000000);
    direct_sc = footlab::bench::ns_per_query(QueryPoints{}, [&](const double* x) { return direct(x); }, 20000);
    compiled_ex = footlab::bench::ns_per_query(QueryPoints{}, [&](const double* x) { return ex.evaluate(x); }, 2000000);
    direct_ex = footlab::bench::ns_per_query(QueryPoints{}, [&](const double* x) { return f(x); }, 2000000);
  }
  state.counters["ns_compiled_swept_cube"] = compiled_sc;
  state.counters["ns_direct_swept_cube"] = direct_sc;
  state.counters["ratio_swept_cube"] = direct_sc / compiled_sc;
  state.counters["ns_compiled_expression"] = compiled_ex;
  state.counters["ns_direct_expression"] = direct_ex;
  state.counters["ratio_expression"] = direct_ex / compiled_ex;
}
BENCHMARK(BM_SpeedRatios)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
