// Flea planning on environments with 1,000 obstacle vertices (§6.1): our reduced visibility
// graph + A* over the shrunk obstacles' sharp corners, against the baseline of one CGAL
// Visibility_2 query (triangular expansion) per graph node, measured in the same run.
#include <chrono>
#include <cmath>
#include <list>

#include <benchmark/benchmark.h>

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arr_walk_along_line_point_location.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangular_expansion_visibility_2.h>

#include "geometry/offset.hpp"
#include "geometry/random_instances.hpp"
#include "geometry/visibility.hpp"
#include "support/rng.hpp"

using namespace footlab;
using namespace footlab::geometry;

namespace {

// 50 star polygons of 20 vertices on a 10 x 5 grid of 4 x 4 cells: 1,000 vertices.
Environment thousand_vertex_environment(std::uint64_t seed) {
  support::Rng rng(seed);
  Environment env;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j)
      env.polygons.push_back(make_polygon(random_star_polygon(rng, {4.0 * i + 2, 4.0 * j + 2}, 1.9, 20)));
  env.start = {Rational(-1), Rational(21, 2)};
  env.goal = {Rational(41), Rational(19, 2)};
  validate_environment(env, "benchmark environment");
  return env;
}

const Environment& environment() {
  static Environment env = thousand_vertex_environment(7);
  return env;
}
constexpr double kRadius = 0.5;  // l_max = 1

double ours_once(std::size_t* nodes) {
  auto t0 = std::chrono::steady_clock::now();
  auto obstacles = shrink_all(environment(), kRadius);
  auto sp = shortest_disk_path(obstacles, environment().start_d(), environment().goal_d());
  benchmark::DoNotOptimize(sp.length);
  if (nodes) *nodes = sp.nodes;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<K>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Visibility = CGAL::Triangular_expansion_visibility_2<Arrangement, CGAL::Tag_true>;

// The baseline's input: the shrunk obstacles as polygons (CGAL's inset, arcs cut into chords)
// in a bounding box, and the query points: every sharp corner, nudged into the free space.
struct Baseline {
  Arrangement arrangement;
  std::vector<K::Point_2> queries;
};

Baseline& baseline() {
  static Baseline b = [] {
    Baseline b;
    std::vector<K::Segment_2> segments;
    auto add = [&](Vec2 p, Vec2 q) {
      if (distance(p, q) > 1e-9) segments.emplace_back(K::Point_2(p.x, p.y), K::Point_2(q.x, q.y));
    };
    for (const auto& poly : environment().polygons)
      for (const auto& component : cgal_inset(poly.exact, Rational(1, 2)))
        for (const auto& c : component) {
          if (!c.circular) {
            add(c.source, c.target);
            continue;
          }
          double a0 = std::atan2(c.source.y - c.centre.y, c.source.x - c.centre.x);
          double a1 = std::atan2(c.target.y - c.centre.y, c.target.x - c.centre.x);
          double sweep = c.counter_clockwise ? a1 - a0 : a0 - a1;
          while (sweep < 0) sweep += 2 * M_PI;
          Vec2 prev = c.source;
          for (int k = 1; k <= 4; ++k) {
            double a = a0 + (c.counter_clockwise ? 1 : -1) * sweep * k / 4;
            Vec2 next = k == 4 ? c.target : Vec2{c.centre.x + c.radius * std::cos(a), c.centre.y + c.radius * std::sin(a)};
            add(prev, next);
            prev = next;
          }
        }
    Vec2 box[4] = {{-3, -3}, {43, -3}, {43, 23}, {-3, 23}};
    for (int k = 0; k < 4; ++k) add(box[k], box[(k + 1) % 4]);
    CGAL::insert(b.arrangement, segments.begin(), segments.end());
    for (const auto& o : shrink_all(environment(), kRadius))
      for (const auto& c : o.corners) {
        Vec2 out = -1e-4 * normalized(c.tangent_a + c.tangent_b);
        b.queries.emplace_back(c.point.x + out.x, c.point.y + out.y);
      }
    return b;
  }();
  return b;
}

double cgal_once() {
  Baseline& b = baseline();
  auto t0 = std::chrono::steady_clock::now();
  Visibility visibility(b.arrangement);
  CGAL::Arr_walk_along_line_point_location<Arrangement> locator(b.arrangement);
  std::size_t faces = 0;
  for (const auto& q : b.queries) {
    auto located = locator.locate(q);
    const Arrangement::Face_const_handle* face = boost::get<Arrangement::Face_const_handle>(&located);
    if (!face) continue;
    Arrangement region;
    visibility.compute_visibility(q, *face, region);
    faces += region.number_of_edges();
  }
  benchmark::DoNotOptimize(faces);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void BM_FleaShortestPath1000(benchmark::State& state) {
  std::size_t nodes = 0;
  for (auto _ : state) ours_once(&nodes);
  state.counters["vertices"] = 1000;
  state.counters["graph_nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_FleaShortestPath1000)->Unit(benchmark::kMillisecond);

void BM_FullVisibilityGraph1000(benchmark::State& state) {
  auto obstacles = shrink_all(environment(), kRadius);
  std::size_t edges = 0;
  for (auto _ : state) {
    auto graph = visibility_graph(obstacles, {environment().start_d(), environment().goal_d()});
    edges = 0;
    for (const auto& adj : graph) edges += adj.size();
    benchmark::DoNotOptimize(edges);
  }
  state.counters["edges"] = static_cast<double>(edges / 2);
}
BENCHMARK(BM_FullVisibilityGraph1000)->Unit(benchmark::kMillisecond);

// Baseline and ours in the same iteration: the ratio CGAL / ours.
void BM_CgalVisibilityPerVertexVsOurs(benchmark::State& state) {
  baseline();
  double ours = 0, cgal = 0;
  for (auto _ : state) {
    ours += ours_once(nullptr);
    cgal += cgal_once();
  }
  double n = static_cast<double>(state.iterations());
  state.counters["ours_ms"] = ours / n;
  state.counters["cgal_visibility_ms"] = cgal / n;
  state.counters["ratio_cgal_over_ours"] = cgal / ours;
  state.counters["queries"] = static_cast<double>(baseline().queries.size());
}
BENCHMARK(BM_CgalVisibilityPerVertexVsOurs)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
