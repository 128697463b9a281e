// Swept volumes (§5.1.2): one query of an approximation beside the direct evaluations of C_z it
// replaces (the thesis's: every body at every sample, with FCL; FCL's broad phase; our pruned
// closed form), and the build of every volume of the transition model on 2 threads.
#include <chrono>
#include <memory>
#include <numbers>

#include <benchmark/benchmark.h>

#include "planners/discrete/swept_baselines.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "support/rng.hpp"
#include "bench/query_timing.hpp"

using namespace footlab::planners;
using namespace footlab::planners::discrete;

namespace {

constexpr std::size_t kPoints = 1 << 14;
// A forward step turning 10 degrees, inside the grid of §5.1.1.
const wpg::Placement kStep{0.15, -0.22, 15 * std::numbers::pi / 180};

const SweptVolume& volume() {
  static const SweptVolume v = [] {
    SweptBuildOptions o;  // the default build: 60,000 samples
    o.meshes = false;
    return build_volume(robot::default_robot(), kStep, o, 1);
  }();
  return v;
}

const SweptDistance& direct() {
  static const SweptDistance d(robot::default_robot(), kStep);
  return d;
}

// Uniform in the volume's box grown by 2 cm (some points outside the box, as in planning).
const std::vector<Eigen::Vector3d>& query_points() {
  static const std::vector<Eigen::Vector3d> pts = [] {
    footlab::support::Rng rng(12345);
    std::vector<Eigen::Vector3d> out;
    const Box3& b = volume().box;
    for (std::size_t i = 0; i < kPoints; ++i) {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = rng.uniform(b.lo[k] - 0.02, b.hi[k] + 0.02);
      out.push_back(p);
    }
    return out;
  }();
  return pts;
}

void BM_SweptQuery(benchmark::State& state) {
  const SweptVolume& v = volume();
  footlab::bench::run_queries(state, query_points(), [&](const Eigen::Vector3d& p) { return v.value(p); });
  state.counters["leaves"] = static_cast<double>(v.approximation.data().leaf_count());
  state.counters["depth"] = static_cast<double>(v.approximation.depth());
}
BENCHMARK(BM_SweptQuery);

void BM_ThesisDirect(benchmark::State& state) {
  const ThesisDirectDistance d(direct().sweep());
  footlab::bench::run_queries(state, query_points(), [&](const Eigen::Vector3d& p) { return d(p); });
  state.counters["bodies"] = static_cast<double>(direct().sweep().shins.size() + direct().sweep().feet.size());
}
BENCHMARK(BM_ThesisDirect);

void BM_BroadphaseDirect(benchmark::State& state) {
  const BroadphaseDirectDistance d(direct().sweep());
  footlab::bench::run_queries(state, query_points(), [&](const Eigen::Vector3d& p) { return d(p); });
}
BENCHMARK(BM_BroadphaseDirect);

void BM_ClosedFormDirect(benchmark::State& state) {
  const SweptDistance& d = direct();
  footlab::bench::run_queries(state, query_points(), [&](const Eigen::Vector3d& p) { return d(p); });
}
BENCHMARK(BM_ClosedFormDirect);

// The query and the three direct evaluations timed back to back in one run (thread CPU time).
// Targets: query <= 50 ns and >= 2,000x the thesis's direct evaluation.
void BM_SweptSpeedRatios(benchmark::State& state) {
  const SweptVolume& v = volume();
  const ThesisDirectDistance thesis(direct().sweep());
  const BroadphaseDirectDistance broad(direct().sweep());
  double query = 0, t = 0, b = 0, c = 0;
  for (auto _ : state) {
    query = footlab::bench::ns_per_query(query_points(), [&](const Eigen::Vector3d& p) { return v.value(p); }, 4000000);
    t = footlab::bench::ns_per_query(query_points(), [&](const Eigen::Vector3d& p) { return thesis(p); }, 2000);
    b = footlab::bench::ns_per_query(query_points(), [&](const Eigen::Vector3d& p) { return broad(p); }, 5000);
    c = footlab::bench::ns_per_query(query_points(), [&](const Eigen::Vector3d& p) { return direct()(p); }, 50000);
  }
  state.counters["ns_query"] = query;
  state.counters["ns_thesis_direct"] = t;
  state.counters["ns_broadphase_direct"] = b;
  state.counters["ns_closed_form_direct"] = c;
  state.counters["ratio_thesis_direct"] = t / query;
  state.counters["ratio_broadphase"] = b / query;
  state.counters["ratio_closed_form"] = c / query;
}
BENCHMARK(BM_SweptSpeedRatios)->Iterations(3)->Unit(benchmark::kMillisecond);

// Every volume of the model (the default build, with meshes) on 2 threads, wall time; target
// <= 5 min. The baseline in the same run: the model itself (wpg transitions), which the build
// needs first.
void BM_BuildAllVolumes(benchmark::State& state) {
  const robot::Robot& r = robot::default_robot();
  double model_s = 0, build_s = 0, cpu_s = 0;
  std::size_t count = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    const auto model = default_transition_model(r, 2);
    auto t1 = std::chrono::steady_clock::now();
    SweptBuildOptions o;
    o.jobs = 2;
    const SweptVolumes v = SweptVolumes::build(r, model, o);
    auto t2 = std::chrono::steady_clock::now();
    model_s = std::chrono::duration<double>(t1 - t0).count();
    build_s = std::chrono::duration<double>(t2 - t1).count();
    cpu_s = v.summary()["build_cpu_seconds"].get<double>();
    count = v.size();
  }
  state.counters["volumes"] = static_cast<double>(count);
  state.counters["s_model"] = model_s;
  state.counters["s_build_wall"] = build_s;
  state.counters["s_build_cpu"] = cpu_s;
  state.counters["fraction_of_5_min"] = build_s / 300;
}
BENCHMARK(BM_BuildAllVolumes)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
