// Benchmarks of the walking pattern generator, each beside its baseline in the same binary:
// half-step generation (at rest, and the thesis's form by closed form, vs the thesis's
// dichotomy), a transition sampled at 5 ms with IK and f_sigma of one transition (both vs the
// frozen code of commit 068dd43, baseline/wpg_baseline.hpp; besides, numeric IK, every FCL pair
// at every sample, and the timing and form used before the at-rest half-steps, T = 1.0 s,
// t1 = 0.35 s), the dynamic filter (vs f_sigma without it), one leg IK (analytic vs Newton).
#include <benchmark/benchmark.h>

#include <time.h>
#include <functional>

#include "bench/planners/wpg/baseline/wpg_baseline.hpp"
#include "planners/wpg/dynamic_filter.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/gait_cost.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/cpu_time.hpp"

namespace {

using namespace footlab::planners;

const robot::Robot& R() { return robot::default_robot(); }
const wpg::Placement kStep{0.2, -0.19, 0.17};


// Sets "baseline_ns" and "speedup" (baseline / ours) from side-by-side timings.
void report_against(benchmark::State& state, const std::function<void()>& ours, const std::function<void()>& baseline) {
  const double o = footlab::support::mean_thread_cpu_ns(ours), b = footlab::support::mean_thread_cpu_ns(baseline);
  state.counters["ours_ns"] = o;
  state.counters["baseline_ns"] = b;
  state.counters["speedup"] = b / o;
}

void BM_HalfStep(benchmark::State& state) {
  auto make = [](wpg::BoundarySolve solve) {
    return [solve] {
      wpg::HalfStep h(R(), wpg::HalfStepKind::upward, robot::Side::left, {0, 0, 0}, kStep, solve);
      benchmark::DoNotOptimize(h);
    };
  };
  const auto ours = make(wpg::BoundarySolve::at_rest), baseline = make(wpg::BoundarySolve::dichotomy);
  for (auto _ : state) ours();
  report_against(state, ours, baseline);
  state.counters["thesis_form_closed_form_ns"] = footlab::support::mean_thread_cpu_ns(make(wpg::BoundarySolve::closed_form));
}
BENCHMARK(BM_HalfStep)->Unit(benchmark::kMicrosecond);

// The transition sampled at 5 ms. Besides the frozen baseline: the analytic IK replaced by
// Newton-Raphson warm-started from the previous sample.
std::vector<wpg::Sample> sample_with_numeric_ik(const wpg::Sequence& seq) {
  const double dt = R().gait.sample_dt;
  std::vector<wpg::Sample> out;
  robot::LegAngles start[2] = {{0, 0, -0.4, 0.8, -0.4, 0}, {0, 0, -0.4, 0.8, -0.4, 0}};
  for (double t = 0; t <= seq.duration() + 1e-9; t += dt) {
    wpg::Sample s;
    s.t = t;
    s.state = seq.at(t);
    const robot::Pose waist = wpg::waist_pose(R(), s.state);
    for (robot::Side side : {robot::Side::right, robot::Side::left}) {
      const auto q = robot::numeric_leg_ik(R(), side, waist, wpg::foot_pose(s.state, side), start[static_cast<int>(side)]);
      s.reachable = s.reachable && q.has_value();
      if (q) robot::set_leg_angles(s.q, side, *q), start[static_cast<int>(side)] = *q;
    }
    out.push_back(s);
  }
  return out;
}

void BM_TransitionSampledWithIK(benchmark::State& state) {
  const auto ours = [] {
    const wpg::Sequence seq = wpg::make_walk(R(), robot::Side::left, {kStep});
    benchmark::DoNotOptimize(wpg::sample(R(), seq, R().gait.sample_dt));
  };
  const auto baseline = [] {
    const wpg::baseline::Sequence seq = wpg::baseline::make_walk(R(), robot::Side::left, {kStep});
    benchmark::DoNotOptimize(wpg::baseline::sample(R(), seq, R().gait.sample_dt));
  };
  for (auto _ : state) ours();
  report_against(state, ours, baseline);
  state.counters["numeric_ik_ns"] = footlab::support::mean_thread_cpu_ns([] {
    const wpg::Sequence seq = wpg::make_walk(R(), robot::Side::left, {kStep});
    benchmark::DoNotOptimize(sample_with_numeric_ik(seq));
  });
  const double samples = static_cast<double>(wpg::sample(R(), wpg::make_walk(R(), robot::Side::left, {kStep}),
                                                         R().gait.sample_dt).size());
  state.counters["samples"] = samples;
  state.counters["ours_ns_per_sample"] = state.counters["ours_ns"] / samples;
  // The same transition with the form and timing used before (thesis's form, T = 1.0 s,
  // t1 = 0.35 s): the work per sample is comparable, the transition lasted 2.0 s instead of 2 T.
  const robot::Robot before = wpg::with_timing(R(), 1.0, 0.35);
  const auto previous = [&] {
    const wpg::Sequence seq = wpg::make_walk(before, robot::Side::left, {kStep}, wpg::BoundarySolve::closed_form);
    benchmark::DoNotOptimize(wpg::sample(before, seq, before.gait.sample_dt));
  };
  const double previous_samples = static_cast<double>(
      wpg::sample(before, wpg::make_walk(before, robot::Side::left, {kStep}, wpg::BoundarySolve::closed_form),
                  before.gait.sample_dt).size());
  state.counters["previous_gait_ns"] = footlab::support::mean_thread_cpu_ns(previous);
  state.counters["previous_gait_ns_per_sample"] = state.counters["previous_gait_ns"] / previous_samples;
}
BENCHMARK(BM_TransitionSampledWithIK)->Unit(benchmark::kMicrosecond);

void BM_FSigma(benchmark::State& state) {
  const robot::SelfCollision collision(R());
  const auto ours = [&] {
    const wpg::Sequence seq = wpg::make_walk(R(), robot::Side::left, {kStep});
    benchmark::DoNotOptimize(wpg::evaluate_feasibility(R(), collision, wpg::sample(R(), seq, R().gait.sample_dt)));
  };
  const auto baseline = [&] {
    const wpg::baseline::Sequence seq = wpg::baseline::make_walk(R(), robot::Side::left, {kStep});
    benchmark::DoNotOptimize(
        wpg::baseline::evaluate_feasibility(R(), collision, wpg::baseline::sample(R(), seq, R().gait.sample_dt)));
  };
  // Besides: the same f_sigma with every non-adjacent pair's FCL distance at every sample.
  const auto all_pairs = [&] {
    const wpg::Sequence seq = wpg::make_walk(R(), robot::Side::left, {kStep});
    const auto samples = wpg::sample(R(), seq, R().gait.sample_dt);
    double sc = 1e9;
    for (const auto& s : samples) {
      const auto frames = robot::body_frames(R(), wpg::waist_pose(R(), s.state), s.q);
      for (const auto& [a, b] : collision.pairs()) sc = std::min(sc, collision.pair_distance(frames, a, b));
    }
    benchmark::DoNotOptimize(sc);
    benchmark::DoNotOptimize(wpg::multibody_zmp(R(), samples));
  };
  for (auto _ : state) ours();
  report_against(state, ours, baseline);
  state.counters["all_pairs_ns"] = footlab::support::mean_thread_cpu_ns(all_pairs);
  const robot::Robot before = wpg::with_timing(R(), 1.0, 0.35);
  state.counters["previous_gait_ns"] = footlab::support::mean_thread_cpu_ns([&] {
    const wpg::Sequence seq = wpg::make_walk(before, robot::Side::left, {kStep}, wpg::BoundarySolve::closed_form);
    benchmark::DoNotOptimize(wpg::evaluate_feasibility(before, collision, wpg::sample(before, seq, before.gait.sample_dt)));
  });
}
BENCHMARK(BM_FSigma)->Unit(benchmark::kMicrosecond);

// The dynamic filter of one transition with f_sigma of its result, beside f_sigma of the
// transition as generated (its baseline: what the filter adds to judging a step).
void BM_DynamicFilter(benchmark::State& state) {
  const robot::SelfCollision collision(R());
  const auto ours = [&] {
    const wpg::Sequence seq = wpg::make_walk(R(), robot::Side::left, {kStep});
    std::vector<wpg::Sample> samples = wpg::sample(R(), seq, R().gait.sample_dt);
    wpg::filter_waist(R(), collision, samples);
    benchmark::DoNotOptimize(wpg::evaluate_feasibility(R(), collision, samples));
  };
  const auto unfiltered = [&] {
    const wpg::Sequence seq = wpg::make_walk(R(), robot::Side::left, {kStep});
    benchmark::DoNotOptimize(wpg::evaluate_feasibility(R(), collision, wpg::sample(R(), seq, R().gait.sample_dt)));
  };
  for (auto _ : state) ours();
  report_against(state, ours, unfiltered);
}
BENCHMARK(BM_DynamicFilter)->Unit(benchmark::kMillisecond);

void BM_LegIK(benchmark::State& state) {
  const robot::Pose waist = robot::yaw_pose(0.05, -0.05, R().gait.waist_height, 0.1);
  const robot::Pose foot = robot::yaw_pose(0.2, -0.19, 0.05, 0.17);
  const auto ours = [&] { benchmark::DoNotOptimize(robot::leg_ik(R(), robot::Side::right, waist, foot)); };
  const auto baseline = [&] {
    benchmark::DoNotOptimize(robot::numeric_leg_ik(R(), robot::Side::right, waist, foot, {0, 0, -0.4, 0.8, -0.4, 0}));
  };
  for (auto _ : state) ours();
  report_against(state, ours, baseline);
}
BENCHMARK(BM_LegIK)->Unit(benchmark::kNanosecond);

}  // namespace
