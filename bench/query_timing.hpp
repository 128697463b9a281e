#pragma once
// Timing of point queries for the benchmarks: the points are cycled through (their count a power
// of two), one query per benchmark iteration, or a fixed number of calls timed in thread CPU
// time (for the ratio counters, which must survive a shared machine).
#include <benchmark/benchmark.h>

#include <cassert>
#include <cstddef>

#include "support/cpu_time.hpp"

namespace footlab::bench {

template <class Points, class Eval>
void run_queries(benchmark::State& state, const Points& points, Eval eval) {
  assert((points.size() & (points.size() - 1)) == 0);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(eval(points[i]));
    i = (i + 1) & (points.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

template <class Points, class Eval>
double ns_per_query(const Points& points, Eval eval, std::size_t calls) {
  double sink = 0;
  const double start = support::thread_cpu_ns();
  for (std::size_t c = 0; c < calls; ++c) sink += eval(points[c & (points.size() - 1)]);
  benchmark::DoNotOptimize(sink);
  return (support::thread_cpu_ns() - start) / static_cast<double>(calls);
}

}  // namespace footlab::bench
