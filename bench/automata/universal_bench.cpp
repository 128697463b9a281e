// Universal reachability (Thm 2.2.2, App. A): time per transition against machine size, beside
// baselines measured in the same binary:
//   - Scan: one pass reading every transition's two big integers (the floor of any algorithm
//     that looks at its input); compare the `transitions_per_s` counters of both.
//   - flat_v2: the code before the third round of the layout (bench/automata/app_a_flat_v2.cpp);
//     BM_WarmVsV2 times it beside the current code and the scan, both laid out into the memory
//     of their previous run as app-a-linear does, and reports `speedup_vs_v2` = v2 / new.
//     BM_Warm times the current code alone that way, phase by phase (layout, conditions 1-2,
//     steps 1-4), with the scan and the search floor (automata/baselines.hpp: one read, a
//     counting sort by source, one search; a subset of App. A's work) beside it.
//   - NineQueries: the 9 reachability queries of §2.2 with the smt engine, at small sizes;
//     its counter `appendix_a_ms` is App. A on the same machine, `ratio` = queries / App. A.
#include <benchmark/benchmark.h>

#include <map>

#include "automata/baselines.hpp"
#include "automata/flat_machine.hpp"
#include "automata/reach.hpp"
#include "bench/automata/app_a_flat_v2.hpp"
#include "automata/universal.hpp"
#include "automata/uturn_random.hpp"
#include "support/cpu_time.hpp"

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

// Thread CPU time: on a loaded machine, wall-clock time counts the other processes too.
using footlab::support::thread_cpu_seconds;

template <class F>
double seconds_of(F&& f) {
  const double t0 = thread_cpu_seconds();
  benchmark::DoNotOptimize(f());
  return thread_cpu_seconds() - t0;
}

double scan_seconds(const Machine& m) {
  return seconds_of([&] { return scan_weights(m); });
}

// What app-a-linear times: the flat layout, conditions 1-2 and steps 1-4.
bool appendix_a(const RandomUturnMachine& rm) {
  const FlatMachine flat(rm.machine);
  return check_involution(flat, rm.involution).ok && decide_universal(flat, 0).universal;
}

void BM_AppendixA(benchmark::State& state) {
  const RandomUturnMachine& rm = machine_of_size(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(appendix_a(rm));
  const double n = static_cast<double>(rm.machine.transition_count());
  state.counters["transitions"] = n;
  state.counters["transitions_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AppendixA)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);

// What app-a-linear times, the way it times it: the layout rebuilt into the memory of the
// previous run, then conditions 1-2 and steps 1-4; counters per phase (thread CPU time).
void BM_Warm(benchmark::State& state) {
  const RandomUturnMachine& rm = machine_of_size(static_cast<std::size_t>(state.range(0)));
  FlatMachine flat;
  flat.rebuild(rm.machine);
  SearchFloor floor;
  double layout = 0, check = 0, decide = 0, scan = 0, floor_time = 0;
  for (auto _ : state) {
    scan += scan_seconds(rm.machine);
    floor_time += seconds_of([&] { return floor.run(rm.machine, 0).reached; });
    layout += seconds_of([&] { flat.rebuild(rm.machine); return flat.edges(); });
    check += seconds_of([&] { return check_involution(flat, rm.involution).ok; });
    decide += seconds_of([&] { return decide_universal(flat, 0).universal; });
  }
  const double n = static_cast<double>(rm.machine.transition_count()) * static_cast<double>(state.iterations());
  state.counters["layout_ns"] = layout / n * 1e9;
  state.counters["check_ns"] = check / n * 1e9;
  state.counters["decide_ns"] = decide / n * 1e9;
  state.counters["total_ns"] = (layout + check + decide) / n * 1e9;
  state.counters["scan_ns"] = scan / n * 1e9;
  state.counters["floor_ns"] = floor_time / n * 1e9;
  state.counters["total_per_floor"] = (layout + check + decide) / floor_time;
}
BENCHMARK(BM_Warm)->Arg(1000)->Arg(3000)->Arg(10000)->Arg(30000)->Arg(100000)->Arg(300000)->Arg(1000000)
    ->Unit(benchmark::kMillisecond);

// The current code and the code before the third round (v2), both laid out into the memory of
// their previous run as app-a-linear does, and the scan, alternating on the same machine in every
// iteration: `speedup_vs_v2` = v2 / new and both ratios to the scan.
void BM_WarmVsV2(benchmark::State& state) {
  const RandomUturnMachine& rm = machine_of_size(static_cast<std::size_t>(state.range(0)));
  FlatMachine flat;
  auto current = [&] {
    flat.rebuild(rm.machine);
    return check_involution(flat, rm.involution).ok && decide_universal(flat, 0).universal;
  };
  flat_v2::AppendixA v2;
  current();
  v2.run(rm.machine, rm.involution);
  double now = 0, before = 0, scan = 0;
  for (auto _ : state) {
    now += seconds_of(current);
    before += seconds_of([&] { return v2.run(rm.machine, rm.involution); });
    scan += scan_seconds(rm.machine);
  }
  const double n = static_cast<double>(rm.machine.transition_count()) * static_cast<double>(state.iterations());
  state.counters["transitions"] = static_cast<double>(rm.machine.transition_count());
  state.counters["new_ns"] = now / n * 1e9;
  state.counters["v2_ns"] = before / n * 1e9;
  state.counters["scan_ns"] = scan / n * 1e9;
  state.counters["speedup_vs_v2"] = before / now;
  state.counters["new_per_scan"] = now / scan;
  state.counters["v2_per_scan"] = before / scan;
}
BENCHMARK(BM_WarmVsV2)->Arg(1000)->Arg(3000)->Arg(10000)->Arg(30000)->Arg(100000)->Arg(300000)->Arg(1000000)
    ->Unit(benchmark::kMillisecond);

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
