#include "reductions/jumpgrid_claims.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "reductions/jumpgrid_3sat.hpp"
#include "reductions/jumpgrid_raster.hpp"
#include "reductions/jumpgrid_solve.hpp"
#include "reductions/sat3_family.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {

namespace {

struct Case {
  std::string family;
  Cnf3 formula;
};

struct Outcome {
  bool sat_cadical = false, sat_enumeration = false;
  std::int64_t ref = 0;
  std::optional<std::int64_t> distance, queue_distance;
  std::size_t polygons = 0, vertices = 0;
  std::uint64_t expected_polygons = 0, cells = 0;
  std::int64_t box_width = 0, box_height = 0;
  int coordinate_bits = 0;  // of the largest |coordinate|
  bool validated = false, solved = false;
  double generate_seconds = 0, solve_seconds = 0;
  std::optional<DecodedPath> decoded;
  bool path_valid = false;
  std::string failure;  // empty: every check passed
};

// Exact pairwise disjointness is quadratic in the polygons, whose bounding boxes all overlap;
// the bitset BFS needs about 3 bits per box point.
constexpr std::size_t kValidatePolygons = 4000;
constexpr std::uint64_t kSolveCells = 600'000'000;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Case> family(const support::ClaimContext& ctx) {
  std::vector<Case> cases;
  for (auto& f : three_variable_formulas_up_to_symmetry(3)) cases.push_back({"3 variables, <= 3 clauses, up to symmetry", f});
  cases.push_back({"all 8 sign patterns (unsat)", all_sign_patterns()});
  std::uint64_t stream = 0;
  const int above = ctx.quick() ? 20 : 60;
  for (int i = 0; i < above; ++i) {
    // Far above the threshold (about 4.27 asymptotically, higher for small k): mostly unsat.
    const int k = 3 + i % 2;
    cases.push_back({"random above threshold (K = 10k)", random_3cnf(k, 10 * k, support::derive_seed(ctx.seed, stream++))});
  }
  const int small = ctx.quick() ? 100 : 400;
  for (int i = 0; i < small; ++i) {
    support::Rng rng(support::derive_seed(ctx.seed, stream++));
    const int k = int(rng.between(3, 4)), K = int(rng.between(1, 10));
    cases.push_back({"random k <= 4, K <= 10", random_3cnf(k, K, rng.next())});
  }
  // Generated and measured, not solved: the box grows like (N L)^2 with N = p_1 ... p_k.
  for (int k = 3; k <= kMaxSieveVariables; ++k)
    cases.push_back({"scaling (K = 2k)", random_3cnf(k, 2 * k, support::derive_seed(ctx.seed, stream++))});
  return cases;
}

int bits_of(const JumpInstance& instance) {
  const LatticeBox box = instance_box(instance);
  const std::int64_t m = std::max({std::abs(box.xlo), std::abs(box.xhi), std::abs(box.ylo), std::abs(box.yhi)});
  return m == 0 ? 0 : 64 - __builtin_clzll(std::uint64_t(m));
}

Outcome run_case(const Case& c) {
  Outcome o;
  o.sat_cadical = solve_with_cadical(c.formula).has_value();
  o.sat_enumeration = solve_by_enumeration(c.formula).has_value();
  auto t0 = std::chrono::steady_clock::now();
  const JumpInstance instance = reduce_3sat_to_jumpgrid(c.formula);
  o.validated = instance.polygons.size() <= kValidatePolygons;
  if (o.validated) validate_instance(instance, "generated instance");  // disjoint, simple, S and G free
  o.generate_seconds = seconds_since(t0);
  o.ref = *instance.ref;
  o.polygons = instance.polygons.size();
  o.vertices = vertex_count(instance);
  o.expected_polygons = expected_polygon_count(c.formula);
  o.coordinate_bits = bits_of(instance);
  const LatticeBox box = instance_box(instance);
  o.box_width = box.xhi - box.xlo + 1, o.box_height = box.yhi - box.ylo + 1;
  o.cells = box_cells(instance);
  o.solved = o.validated && o.cells <= kSolveCells;
  if (o.solved) {
    const JumpSolution s = solve_instance(instance);
    o.solve_seconds = s.stats.raster_seconds + s.stats.search_seconds;
    o.distance = s.jumps;
    if (o.cells <= 2'000'000) o.queue_distance = solve_instance(instance, JumpSolver::queue).jumps;
    if (s.jumps) {
      o.path_valid = !path_error(instance, s.path) && std::int64_t(s.path.size()) - 1 == *s.jumps;
      o.decoded = decode_path(instance, c.formula, s.path);
    }
  }
  const bool sat = o.sat_cadical;
  if (o.sat_cadical != o.sat_enumeration) o.failure = "CaDiCaL and enumeration disagree";
  else if (o.polygons != o.expected_polygons) o.failure = "polygon count differs from the formula";
  else if (!o.solved) return o;
  else if (!o.distance) o.failure = "G unreachable";
  else if (!o.path_valid) o.failure = "the solver's path failed the independent check";
  else if (o.queue_distance && *o.queue_distance != *o.distance) o.failure = "bitset and queue BFS disagree";
  else if (*o.distance < o.ref) o.failure = "distance below ref";
  else if (sat != (*o.distance == o.ref)) o.failure = sat ? "satisfiable but distance > ref" : "unsatisfiable but distance = ref";
  else if (sat && !(o.decoded && o.decoded->satisfies)) o.failure = "decoded assignment does not satisfy the formula";
  return o;
}

// One row per family and k: how many formulas, their sizes and solve times.
void write_size_summary(const std::vector<Case>& cases, const std::vector<Outcome>& outcomes,
                        const std::filesystem::path& out) {
  struct Group {
    std::size_t formulas = 0, sat = 0, solved = 0, polygons_min = SIZE_MAX, polygons_max = 0, vertices_max = 0;
    double cells_max = 0, solve_total = 0, solve_max = 0;
    int bits_max = 0;
  };
  std::map<std::pair<std::string, int>, Group> groups;
  std::vector<std::pair<std::string, int>> order;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto key = std::make_pair(cases[i].family, cases[i].formula.variables);
    if (!groups.count(key)) order.push_back(key);
    Group& g = groups[key];
    const Outcome& o = outcomes[i];
    ++g.formulas, g.sat += o.sat_cadical, g.solved += o.solved;
    g.polygons_min = std::min(g.polygons_min, o.polygons), g.polygons_max = std::max(g.polygons_max, o.polygons);
    g.vertices_max = std::max(g.vertices_max, o.vertices);
    g.cells_max = std::max(g.cells_max, double(o.box_width) * double(o.box_height));
    g.solve_total += o.solve_seconds, g.solve_max = std::max(g.solve_max, o.solve_seconds);
    g.bits_max = std::max(g.bits_max, o.coordinate_bits);
  }
  support::CsvTable table({"family", "k", "formulas", "sat", "solved", "polygons_min", "polygons_max", "vertices_max",
                           "box_points_max", "coordinate_bits_max", "solve_s_mean", "solve_s_max"});
  for (const auto& key : order) {
    const Group& g = groups[key];
    table.add_row({key.first, (long long)key.second, (long long)g.formulas, (long long)g.sat, (long long)g.solved,
                   (long long)g.polygons_min, (long long)g.polygons_max, (long long)g.vertices_max, g.cells_max,
                   (long long)g.bits_max, g.solved ? g.solve_total / double(g.solved) : 0.0, g.solve_max});
  }
  table.write(out);
}

support::ClaimResult run_thm_2_4(const support::ClaimContext& ctx) {
  const std::vector<Case> cases = family(ctx);
  std::vector<Outcome> outcomes(cases.size());
  {
    support::Progress progress("thm-2.4 formulas", cases.size(), ctx.progress);
    support::parallel_for(cases.size(), ctx.jobs, [&](std::size_t i) {
      outcomes[i] = run_case(cases[i]);
      progress.advance();
    });
    progress.finish();
  }
  support::CsvTable table({"family", "k", "K", "sat_cadical", "sat_enumeration", "ref", "distance", "queue_distance",
                           "polygons", "expected_polygons", "vertices", "box_width", "box_height", "cells",
                           "coordinate_bits", "validated", "generate_s", "solve_s", "decoded_lane", "check"});
  std::size_t failures = 0, sat_count = 0, unsat_count = 0, solved = 0;
  std::string first_failure;
  support::Series solve_time, scaling_polygons, scaling_bound, scaling_bits;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Outcome& o = outcomes[i];
    const Cnf3& f = cases[i].formula;
    if (!o.failure.empty() && failures++ == 0) first_failure = cases[i].family + ": " + o.failure + "\n" + to_dimacs(f);
    if (o.solved) (o.sat_cadical ? sat_count : unsat_count) += 1, ++solved;
    table.add_row({cases[i].family, (long long)f.variables, (long long)f.clauses.size(),
                   std::string(o.sat_cadical ? "sat" : "unsat"), std::string(o.sat_enumeration ? "sat" : "unsat"),
                   (long long)o.ref,
                   o.distance ? support::CsvTable::Cell((long long)*o.distance) : std::string(o.solved ? "none" : "-"),
                   o.queue_distance ? support::CsvTable::Cell((long long)*o.queue_distance) : std::string("-"),
                   (long long)o.polygons, (long long)o.expected_polygons, (long long)o.vertices,
                   (long long)o.box_width, (long long)o.box_height, double(o.box_width) * double(o.box_height),
                   (long long)o.coordinate_bits,
                   std::string(o.validated ? "yes" : "no"), o.generate_seconds, o.solve_seconds,
                   o.decoded ? support::CsvTable::Cell((long long)o.decoded->lane) : std::string("-"),
                   o.failure.empty() ? std::string(o.solved ? "ok" : "ok (size only)") : o.failure});
    if (o.solved) solve_time.x.push_back(double(o.cells)), solve_time.y.push_back(std::max(o.solve_seconds, 1e-6));
    if (cases[i].family.rfind("scaling", 0) == 0) {
      // Every clause has at most 1 + 3 p_k p_(k-1) strips (its two largest moduli at most p_k, p_(k-1)).
      const std::vector<std::int64_t> moduli = sieve_moduli(f.variables);
      const double pk = double(moduli.back()), pk1 = double(moduli[moduli.size() - 2]);
      scaling_polygons.x.push_back(f.variables), scaling_polygons.y.push_back(double(o.polygons));
      scaling_bound.x.push_back(f.variables), scaling_bound.y.push_back(double(f.clauses.size()) * (1 + 3 * pk * pk1));
      scaling_bits.x.push_back(f.variables), scaling_bits.y.push_back(o.coordinate_bits);
    }
  }
  table.write(ctx.artifact("thm-2.4-instances.csv"));
  write_size_summary(cases, outcomes, ctx.artifact("thm-2.4-sizes.csv"));
  {
    support::LinePlot plot;
    plot.title = "thm-2.4: exact solve time of the generated instances (k <= 4)";
    plot.x_label = "lattice points of the box";
    plot.y_label = "raster + bitset BFS, seconds";
    plot.x_log = plot.y_log = true;
    plot.add("one formula", solve_time.x, solve_time.y, support::Series::Style::points);
    plot.save(ctx.artifact("thm-2.4-solve-time.svg"));
  }
  {
    support::LinePlot plot;
    plot.title = "thm-2.4: size of the sieve layout, K = 2k clauses";
    plot.x_label = "k (variables)";
    plot.y_label = "polygons (4 vertices each)";
    plot.y_log = true;
    plot.add("generated = sum over clauses of 1 + bc + ac + ab", scaling_polygons.x, scaling_polygons.y,
             support::Series::Style::points);
    plot.add("polynomial bound K (1 + 3 p_k p_(k-1))", scaling_bound.x, scaling_bound.y, support::Series::Style::line);
    plot.save(ctx.artifact("thm-2.4-size.svg"));
  }
  {
    support::LinePlot plot;
    plot.title = "thm-2.4: bits of the largest coordinate, K = 2k clauses";
    plot.x_label = "k (variables)";
    plot.y_label = "bits";
    plot.add("generated", scaling_bits.x, scaling_bits.y, support::Series::Style::points);
    plot.save(ctx.artifact("thm-2.4-bits.svg"));
  }
  support::ClaimResult r;
  r.artifacts = {"thm-2.4-sizes.csv", "thm-2.4-solve-time.svg", "thm-2.4-size.svg", "thm-2.4-bits.svg",
                 "thm-2.4-instances.csv"};
  std::ostringstream ours;
  ours << solved << " formulas solved (" << sat_count << " sat, " << unsat_count << " unsat): distance = ref iff sat in "
       << solved - std::min(solved, failures) << "/" << solved << "; " << cases.size() - solved
       << " more generated for size only (k up to " << kMaxSieveVariables << ")";
  r.ours = ours.str();
  const std::string largest = scaling_polygons.y.empty() ? "-" : std::to_string((long long)scaling_polygons.y.back());
  r.comparisons = {
      {"distance = ref iff satisfiable", "yes (App. D)",
       std::to_string(solved - std::min(solved, failures)) + " of " + std::to_string(solved) + " formulas"},
      {"distance > ref if unsatisfiable", "yes", std::to_string(unsat_count) + " unsatisfiable formulas checked"},
      {"decoded assignment satisfies", "yes", failures == 0 ? "every optimal path" : "see CSV"},
      {"polygons / vertices", "polynomial in k and K",
       "sum over clauses of 1 + bc + ac + ab (moduli a, b, c: primes <= p_k), 4 vertices each; " + largest +
           " polygons at k = " + std::to_string(kMaxSieveVariables) + ", K = " + std::to_string(2 * kMaxSieveVariables)},
      {"coordinate bits", "polynomial in k and K",
       "O(k log k): " + (scaling_bits.y.empty() ? std::string("-") : std::to_string(int(scaling_bits.y.back()))) +
           " bits at k = " + std::to_string(kMaxSieveVariables)},
  };
  r.measured = {{"formulas", cases.size()}, {"solved", solved}, {"satisfiable", sat_count},
                {"unsatisfiable", unsat_count}, {"failures", failures}};
  r.details =
      "Satisfiability is decided by CaDiCaL (C++ API) and, as a second opinion, by enumerating the 2^k assignments. "
      "Every instance is generated by `reduce 3sat-jumpgrid` (the sieve layout of docs/reduction-3sat.md: lanes "
      "numbered by the Chinese remainder theorem, one sieve of thin slanted strips per clause), validated exactly "
      "(simple, pairwise disjoint polygons; up to " + std::to_string(kValidatePolygons) + " polygons), solved by the "
      "bitset BFS (cross-checked by the queue BFS on boxes up to 2*10^6 points), its path replayed by the "
      "independent checker and decoded. Formulas with k >= 5 are generated and measured only: their boxes have "
      "more than 10^10 points.";
  if (failures > 0) {
    r.verdict = support::Verdict::failed;
    r.reason = std::to_string(failures) + " formulas failed a check; first: " + first_failure;
  } else {
    r.verdict = support::Verdict::reproduced;
  }
  return r;
}

}  // namespace

std::vector<support::Claim> jumpgrid_claims() {
  return {{"thm-2.4", "§2.4, App. D", "3-SAT reduces to the 2D discrete jump shortest path problem",
           "the 2D discrete jump shortest path problem is NP-hard: distance = ref iff the 3-CNF is satisfiable",
           run_thm_2_4}};
}

}  // namespace footlab::reductions
