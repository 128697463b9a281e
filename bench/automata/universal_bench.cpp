// Universal reachability (Thm 2.2.2, App. A): time per transition against machine size, beside
// two baselines measured in the same binary:
//   - Scan: one pass reading every transition's two big integers (the floor of any algorithm
//     that looks at its input); compare the `transitions_per_s` counters of both.
//   - NineQueries: the 9 reachability queries of §2.2 with the smt engine, at small sizes;
//     its counter `appendix_a_ms` is App. A on the same machine, `ratio` = queries / App. A.
#include <benchmark/benchmark.h>

#include <map>

#include "automata/reach.hpp"
#include "automata/universal.hpp"
#include "automata/uturn_random.hpp"

namespace {
using namespace footlab::automata;

const RandomUturnMachine& machine_of_size(std::size_t n) {
  static std::map<std::size_t, RandomUturnMachine> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  footlab::support::Rng rng(n);
  RandomUturnSpec spec;
  spec.states = std::max<std::size_t>(n / 10, 2);
  spec.transitions = n / 2 - spec.states - spec.states / 2;
  spec.max_weight = 1'000'000;
  return cache.emplace(n, random_uturn_machine(spec, rng)).first->second;
}

double scan_seconds(const Machine& m) {
  const auto t0 = std::chrono::steady_clock::now();
  long parity = 0;
  for (const Transition& t : m.transitions()) parity += mpz_odd_p(t.dx.get_mpz_t()) + mpz_odd_p(t.dy.get_mpz_t());
  benchmark::DoNotOptimize(parity);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_AppendixA(benchmark::State& state) {
  const RandomUturnMachine& rm = machine_of_size(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const InvolutionCheck c = check_involution(rm.machine, rm.involution);
    const UniversalResult r = decide_universal(rm.machine, 0);
    benchmark::DoNotOptimize(c.ok);
    benchmark::DoNotOptimize(r.universal);
  }
  const double n = static_cast<double>(rm.machine.transition_count());
  state.counters["transitions"] = n;
  state.counters["transitions_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AppendixA)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);

void BM_Scan(benchmark::State& state) {
  const RandomUturnMachine& rm = machine_of_size(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(scan_seconds(rm.machine));
  state.counters["transitions_per_s"] =
      benchmark::Counter(static_cast<double>(rm.machine.transition_count()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Scan)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);

void BM_NineQueries(benchmark::State& state) {
  const RandomUturnMachine& rm = machine_of_size(static_cast<std::size_t>(state.range(0)));
  const Machine& m = rm.machine;
  double ours = 0;
  for (auto _ : state) {
    bool all = true;
    for (int u = -1; u <= 1 && all; ++u)
      for (int v = -1; v <= 1 && all; ++v) all = reach(ReachQuery{&m, {0, 0, 0}, {0, u, v}}).reachable;
    benchmark::DoNotOptimize(all);
    state.PauseTiming();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(decide_universal(m, 0).universal);
    ours += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.ResumeTiming();
  }
  state.counters["appendix_a_ms"] = ours / static_cast<double>(state.iterations()) * 1e3;
  state.counters["ratio"] = benchmark::Counter(ours,
                                               benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NineQueries)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
