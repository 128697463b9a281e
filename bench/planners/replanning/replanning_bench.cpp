// Benchmark of the replanner (issue 17, item 5): the time from an event to a repaired,
// resmoothed motion ready for the buffer (the planner's check of the motion plus the repair), on
// the Fig. 5.11-like bar scene and on the reconstructed Setup 1 with a box dropped on its plan,
// beside the baseline of planning and smoothing the whole walk again from the same footprint.
// A step of our gait lasts 2.4 to 4.8 s (docs/replanning.md); the target is 100 ms.
#include <benchmark/benchmark.h>

#include "planners/discrete/swept_direct.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "planners/replanning/replanner.hpp"
#include "planners/scene/surface_points.hpp"

namespace {

using namespace footlab::planners;

const robot::Robot& R() { return robot::default_robot(); }

const discrete::TransitionModel& model() {
  static const discrete::TransitionModel m{discrete::default_transition_model(R(), 2), R().gait.via_z};
  return m;
}

const discrete::LowerLegModel& legs() {
  static const discrete::LowerLegModel l = discrete::LowerLegModel::direct(R(), model(), 2);
  return l;
}

struct Case {
  replanning::Scenario scenario;
  std::unique_ptr<discrete::SimpleSetup> base;
  replanning::Motion motion;
  scene::Scene moved;
  double t = 0;
};

// The scenario's first motion, and the scene after its first event (at its time).
Case make_case(replanning::Scenario scenario) {
  Case c;
  c.scenario = std::move(scenario);
  c.base = std::make_unique<discrete::SimpleSetup>(R(), c.scenario.scene, model(), legs(),
                                                   c.scenario.settings.point_spacing, 2);
  replanning::Replanner planner(*c.base, c.scenario.settings, 1);
  replanning::Work w;
  c.motion = *planner.initial(replanning::scene_of(c.scenario, replanning::world_after(c.scenario, 0)), w);
  c.moved = replanning::scene_of(c.scenario, replanning::world_after(c.scenario, 1));
  c.t = c.scenario.events.at(0).t;
  return c;
}

const Case& bar() {
  static const Case c = make_case(replanning::read_scenario(scene::example_path("replan-bar.json")));
  return c;
}

// Setup 1 with a block of 20 cm dropped on the first plan, 3 steps ahead of the robot at t = 3 s.
const Case& setup1() {
  static const Case c = [] {
    replanning::Scenario s;
    s.scene = scene::read_scene(scene::example_path("setup1-bedroom.json"));
    discrete::SimpleSetup base(R(), s.scene, model(), legs(), s.settings.point_spacing, 2);
    replanning::Replanner planner(base, s.settings, 1);
    replanning::Work w;
    const replanning::Motion first = *planner.initial(s.scene, w);
    replanning::Event e;
    e.t = 3.0;
    e.kind = replanning::Event::Kind::add_box;
    const scene::Footprint& f = first.footprints.at(std::min(first.step_at(e.t) + 3, first.footprints.size() - 1));
    e.new_box.centre = {f.x, f.y, 0.1};
    e.new_box.size = {0.2, 0.2, 0.2};
    e.box = s.scene.boxes.size();
    s.events.push_back(e);
    return make_case(std::move(s));
  }();
  return c;
}

void repair(benchmark::State& state, const Case& c) {
  for (auto _ : state) {
    replanning::Replanner planner(*c.base, c.scenario.settings, 1);
    replanning::Work w;
    const bool valid = planner.still_valid(c.motion, c.moved, c.t, w);
    auto h = planner.repair(c.motion, c.moved, c.t, w);
    benchmark::DoNotOptimize(valid);
    benchmark::DoNotOptimize(h);
    state.counters["kept_steps"] = h ? double(h->first_step) : -1;
    state.counters["new_steps"] = h ? double(h->new_steps) : -1;
    state.counters["charged_s"] = replanning::CostModel{}.seconds(w);
  }
}

// Baseline: plan and smooth from the same footprint as the repair, from scratch.
void replan_from_scratch(benchmark::State& state, const Case& c) {
  for (auto _ : state) {
    replanning::Replanner planner(*c.base, c.scenario.settings, 1);
    replanning::Work w;
    scene::Scene s = c.moved;
    std::size_t k = 0;
    while (k < c.motion.steps.size() && c.motion.seq.start(c.motion.landing(k)) < c.t + c.scenario.settings.commit_s) ++k;
    s.start = c.motion.footprints[k];
    auto m = planner.initial(s, w);
    benchmark::DoNotOptimize(m);
  }
}

// The lower-leg sign test of the planners' checks (the direct C_z <= 0 at an obstacle point,
// §5.1.2), on the points a check of every transition from every footprint of the bar case's
// first motion meets in the moved scene: the exact minimum compared with 0 (before) beside the
// sign test that stops at the first body within the margin (within_margin, the same answers).
// Its ratio rescales the cost model's per-point constant (docs/replanning.md).
struct SignCase {
  std::vector<discrete::SweptDistance> distances;  // per transition of the left model
  std::vector<std::pair<std::size_t, Eigen::Vector3d>> tests;  // transition, point (left frame)
};

const SignCase& sign_case() {
  static const SignCase c = [] {
    SignCase s;
    for (const auto& step : model().left) s.distances.emplace_back(R(), step);
    const discrete::ObstaclePoints points(scene::surface_points(bar().moved, bar().scenario.settings.point_spacing));
    std::vector<Eigen::Vector3d> near;
    for (const scene::Footprint& f : bar().motion.footprints)
      for (std::size_t i = 0; i < s.distances.size(); ++i) {
        const auto b = s.distances[i].sweep().bounds();
        const double m = s.distances[i].margin();
        const discrete::Box3 left{b[0] - Eigen::Vector3d::Constant(m), b[1] + Eigen::Vector3d::Constant(m)};
        near.clear();
        points.query(f, f.foot == robot::Side::left ? left : left.mirrored(), near);
        for (const auto& p : near) s.tests.emplace_back(i, discrete::to_left_frame(p, f.foot));
      }
    return s;
  }();
  return c;
}

void sign_test(benchmark::State& state, bool early_exit) {
  const SignCase& c = sign_case();
  std::size_t inside = 0;
  for (auto _ : state) {
    inside = 0;
    for (const auto& [i, p] : c.tests) inside += early_exit ? c.distances[i].within_margin(p) : c.distances[i](p) <= 0;
    benchmark::DoNotOptimize(inside);
  }
  state.counters["points"] = double(c.tests.size());
  state.counters["inside"] = double(inside);
  state.counters["per_point"] = benchmark::Counter(double(c.tests.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                                               benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(sign_test, exact_minimum, false)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(sign_test, within_margin, true)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(repair, bar, bar())->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(replan_from_scratch, bar, bar())->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(repair, setup1, setup1())->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(replan_from_scratch, setup1, setup1())->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
