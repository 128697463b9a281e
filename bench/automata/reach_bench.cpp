// Engine smt on random strongly connected machines (|T| = 4|Q|, weights up to 2^64), and
// smt against the bfs baseline on the same far-target instances (ratio as a counter).
#include <benchmark/benchmark.h>

#include "automata/random_machine.hpp"
#include "automata/reach.hpp"

namespace footlab::automata {
namespace {

struct Instance {
  Machine machine;
  Configuration source, target;
};

Instance scaling_instance(std::size_t states, std::uint64_t seed, bool reachable) {
  support::Rng rng(seed);
  RandomMachineSpec spec{states, 4 * states, BigInt(1) << 64, reachable ? 0u : 7u};
  RandomMachine rm = random_machine(spec, rng);
  const Configuration s{0, 0, 0};
  Configuration t = random_walk_end(rm.machine, s, 5 * states, rng);
  if (!reachable) t = unreachable_target(rm, s, t, rng);
  return Instance{std::move(rm.machine), s, t};
}

void BM_SmtRandom(benchmark::State& state) {
  const auto states = static_cast<std::size_t>(state.range(0));
  const bool reachable = state.range(1) != 0;
  std::vector<Instance> instances;
  for (std::uint64_t i = 0; i < 5; ++i) instances.push_back(scaling_instance(states, 100 + i, reachable));
  std::size_t k = 0, correct = 0, runs = 0;
  for (auto _ : state) {
    const Instance& in = instances[k++ % instances.size()];
    ReachQuery q{&in.machine, in.source, in.target};
    const ReachResult r = reach(q);
    correct += r.reachable == reachable;
    ++runs;
    benchmark::DoNotOptimize(r.reachable);
  }
  state.counters["correct_fraction"] = static_cast<double>(correct) / static_cast<double>(runs);
}
BENCHMARK(BM_SmtRandom)->ArgsProduct({{10, 100, 200, 1000}, {1, 0}})->Unit(benchmark::kMillisecond);

// Weights in 100 * [-3, 3]^2, target >= 10^4 away: bfs is exact in a box of that size.
Instance far_instance(std::uint64_t seed) {
  support::Rng rng(seed);
  const RandomMachine rm = random_machine(RandomMachineSpec{20, 80, 3, 0}, rng);
  Machine scaled;
  for (StateId q = 0; q < rm.machine.state_count(); ++q) scaled.add_state(rm.machine.state_name(q));
  for (const Transition& t : rm.machine.transitions()) scaled.add_transition(t.from, 100 * t.dx, 100 * t.dy, t.to);
  const Configuration s{0, 0, 0};
  const Configuration t = drifting_walk_end(scaled, s, 10000, rng);
  return Instance{std::move(scaled), s, t};
}

void BM_SmtVersusBfsFarTarget(benchmark::State& state) {
  const Instance in = far_instance(7);
  const BigInt distance = abs(in.target.x) > abs(in.target.y) ? BigInt(abs(in.target.x)) : BigInt(abs(in.target.y));
  ReachQuery q{&in.machine, in.source, in.target};
  double smt = 0, bfs = 0;
  bool agree = true;
  for (auto _ : state) {
    q.engine = Engine::smt;
    const ReachResult a = reach(q);
    q.engine = Engine::bfs;
    q.box = support::to_int64(distance) + 1000;
    const ReachResult b = reach(q);
    smt += a.stats.seconds;
    bfs += b.stats.seconds;
    agree = agree && a.reachable == b.reachable;
  }
  state.counters["distance"] = distance.get_d();
  state.counters["smt_ms"] = 1000 * smt / static_cast<double>(state.iterations());
  state.counters["bfs_ms"] = 1000 * bfs / static_cast<double>(state.iterations());
  state.counters["bfs_over_smt"] = bfs / smt;
  state.counters["agree"] = agree;
}
BENCHMARK(BM_SmtVersusBfsFarTarget)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace footlab::automata
