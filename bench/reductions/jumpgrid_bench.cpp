// Bitset BFS vs queue BFS on the same random jump instances (§2.4): lattice points per second
// of each and their ratio, measured in the same run. Targets: >= 20x the queue BFS and >= 10^9
// point updates per second on one core.
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>

#include "reductions/jumpgrid_random.hpp"
#include "reductions/jumpgrid_solve.hpp"
#include "support/error.hpp"

namespace {
using namespace footlab::reductions;

const JumpGrid& grid_of_side(std::int64_t side, JumpInstance* instance_out = nullptr) {
  static std::map<std::int64_t, std::pair<JumpInstance, JumpGrid>> cache;
  auto it = cache.find(side);
  if (it == cache.end()) {
    RandomJumpOptions o;
    o.width = o.height = side;
    o.tile = 16, o.density = 0.6;
    JumpInstance i = random_jump_instance(o, 20130701);
    JumpGrid g = rasterise(i, "bench", std::uint64_t{1} << 34);
    it = cache.emplace(side, std::make_pair(std::move(i), std::move(g))).first;
  }
  if (instance_out) *instance_out = it->second.first;
  return it->second.second;
}

double seconds_of(const auto& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Both solvers on the same instance in every iteration; the counters give the ratio.
void BM_BitsetVsQueue(benchmark::State& state) {
  const std::int64_t side = state.range(0);
  const JumpGrid& grid = grid_of_side(side);
  const LatticePoint s{0, 0}, g{side - 1, side - 1};
  double bitset_s = 0, queue_s = 0;
  std::uint64_t bitset_updates = 0;
  for (auto _ : state) {
    JumpSolution a, b;
    bitset_s += seconds_of([&] { a = solve_bitset(grid, s, g); });
    queue_s += seconds_of([&] { b = solve_queue(grid, s, g); });
    footlab::ensure(a.jumps == b.jumps, "bench: the solvers disagree");
    bitset_updates += a.stats.updates;
    benchmark::DoNotOptimize(a.jumps);
  }
  const double cells = double(grid.cells()) * double(state.iterations());
  state.counters["bitset_cells_per_s"] = cells / bitset_s;
  state.counters["queue_cells_per_s"] = cells / queue_s;
  state.counters["speedup"] = queue_s / bitset_s;
  state.counters["bitset_point_updates_per_s"] = double(bitset_updates) / bitset_s;
  state.counters["cells"] = double(grid.cells());
}
BENCHMARK(BM_BitsetVsQueue)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond)->Iterations(2);

// The bitset solver alone on a box of about 10^9 points (rasterisation included).
void BM_BitsetGigaCell(benchmark::State& state) {
  const std::int64_t side = state.range(0);
  RandomJumpOptions o;
  o.width = o.height = side;
  o.tile = 16, o.density = 0.6;
  const JumpInstance instance = random_jump_instance(o, 20130701);
  JumpSolution a;
  for (auto _ : state) {
    a = solve_instance(instance, JumpSolver::bitset, "bench", std::uint64_t{1} << 34);
    benchmark::DoNotOptimize(a.jumps);
  }
  const double seconds = a.stats.raster_seconds + a.stats.search_seconds;
  state.counters["cells"] = double(a.stats.cells);
  state.counters["raster_s"] = a.stats.raster_seconds;
  state.counters["search_s"] = a.stats.search_seconds;
  state.counters["cells_per_s"] = double(a.stats.cells) / seconds;
  state.counters["point_updates_per_s"] = double(a.stats.updates) / a.stats.search_seconds;
  state.counters["memory_MiB"] = double(a.stats.memory_bytes) / (1 << 20);
  state.counters["jumps"] = a.jumps ? double(*a.jumps) : -1;
}
BENCHMARK(BM_BitsetGigaCell)->Arg(31623)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
