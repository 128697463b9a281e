#include "planners/approx/claims.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "planners/approx/accuracy.hpp"
#include "planners/approx/approximator.hpp"
#include "planners/approx/compiled.hpp"
#include "planners/approx/render.hpp"
#include "planners/approx/swept_cube.hpp"
#include "planners/approx/test_functions.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"
#include "support/text.hpp"
#include "support/timing.hpp"

namespace footlab::planners::approx {

namespace {

using support::ClaimContext;
using support::ClaimResult;
using support::Verdict;

std::string percent(double share) {
  std::ostringstream s;
  s.precision(3);
  s << 100 * share << "%";
  return s.str();
}

// Sign accuracy of `f` on the test points whose true values are `truth`.
SignAccuracy measure(const CompiledApproximation& f, const std::vector<double>& points, const std::vector<double>& truth) {
  SignAccuracy acc;
  const std::size_t m = f.dimension();
  for (std::size_t i = 0; i < truth.size(); ++i) acc.add(truth[i], f.evaluate(&points[i * m]));
  return acc;
}

struct Curve {
  std::vector<double> samples, error, leaves;
};

// The first budget from which on the error stays at or below `level`; 0 if never.
double samples_needed(const Curve& c, double level) {
  double needed = 0;
  for (std::size_t i = c.error.size(); i-- > 0;) {
    if (c.error[i] > level) break;
    needed = c.samples[i];
  }
  return needed;
}

ClaimResult run_convergence(const ClaimContext& ctx) {
  const std::size_t test_points = ctx.quick() ? 50000 : 1000000;
  std::vector<double> budgets;
  for (double b = 250; b <= (ctx.quick() ? 64000 : 512000); b *= 2) budgets.push_back(b);
  const auto& functions = test_functions();
  const std::vector<SamplingVariant> variants{SamplingVariant::uniform, SamplingVariant::farthest, SamplingVariant::spill};

  // The fixed test points and the true signs, one set per function.
  std::vector<std::vector<double>> points(functions.size()), truth(functions.size());
  support::parallel_for(functions.size(), ctx.jobs, [&](std::size_t f) {
    points[f] = uniform_points(functions[f].box, test_points, support::derive_seed(ctx.seed, 1000 + f));
    const std::size_t m = functions[f].box.dimension();
    truth[f].resize(test_points);
    for (std::size_t i = 0; i < test_points; ++i) truth[f][i] = functions[f].function(&points[f][i * m]);
  });

  const std::size_t runs = functions.size() * variants.size();
  std::vector<Curve> curves(runs);
  support::Progress progress("thm-3.3.1", runs * budgets.size(), ctx.progress);
  support::parallel_for(runs, ctx.jobs, [&](std::size_t r) {
    const TestFunction& tf = functions[r / variants.size()];
    Parameters p;
    p.variant = variants[r % variants.size()];
    p.positive_probability = tf.positive_probability;
    p.seed = support::derive_seed(ctx.seed, r);
    Approximator a(tf.box, tf.function, Basis::affine(tf.box.dimension()), p);
    for (double b : budgets) {
      a.run_until(static_cast<std::size_t>(b));
      const CompiledApproximation c = compile(a, Provenance{tf.name});
      const SignAccuracy acc = measure(c, points[r / variants.size()], truth[r / variants.size()]);
      curves[r].samples.push_back(static_cast<double>(a.sample_count()));
      curves[r].error.push_back(acc.misclassified());
      curves[r].leaves.push_back(static_cast<double>(c.data().leaf_count()));
      progress.advance();
    }
  });
  progress.finish();

  ClaimResult result;
  support::CsvTable table({"function", "dimension", "variant", "samples", "leaves", "misclassified"});
  support::CsvTable needed({"function", "variant", "samples_for_1pct", "samples_for_0.1pct", "final_misclassified"});
  std::vector<std::string> not_decreasing;
  support::Json measured = support::Json::array();
  double worst_ratio = 0;
  for (std::size_t f = 0; f < functions.size(); ++f) {
    support::LinePlot plot;
    plot.title = functions[f].name + ": misclassified share vs samples (" + std::to_string(test_points) + " test points)";
    plot.x_label = "samples";
    plot.y_label = "misclassified share of B0";
    plot.x_log = plot.y_log = true;
    std::string best_line;
    double best_final = 2;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const Curve& c = curves[f * variants.size() + v];
      const std::string vname = to_string(variants[v]);
      for (std::size_t i = 0; i < c.samples.size(); ++i)
        table.add_row({functions[f].name, static_cast<long long>(functions[f].box.dimension()), vname, c.samples[i],
                       c.leaves[i], c.error[i]});
      const double n1 = samples_needed(c, 0.01), n01 = samples_needed(c, 0.001);
      auto cell = [](double n) -> support::CsvTable::Cell {
        if (n > 0) return n;
        return std::string("not reached");
      };
      needed.add_row({functions[f].name, vname, cell(n1), cell(n01), c.error.back()});
      // A log plot needs positive values: an error of 0 is drawn at half a test point.
      std::vector<double> y = c.error;
      for (double& e : y) e = std::max(e, 0.5 / static_cast<double>(test_points));
      plot.add(vname, c.samples, y);
      const double ratio = c.error.front() > 0 ? c.error.back() / c.error.front() : 0;
      worst_ratio = std::max(worst_ratio, ratio);
      if (!(c.error.back() <= 0.25 * c.error.front())) not_decreasing.push_back(functions[f].name + "/" + vname);
      measured.push_back({{"function", functions[f].name}, {"variant", vname}, {"samples", c.samples},
                          {"misclassified", c.error}, {"samples_for_1pct", n1}, {"samples_for_0.1pct", n01}});
      if (c.error.back() < best_final) {
        best_final = c.error.back();
        best_line = vname + ": " + percent(c.error.back()) + " at " + std::to_string(static_cast<long>(c.samples.back())) +
                    " samples; 1% from " + (n1 > 0 ? std::to_string(static_cast<long>(n1)) : "not reached") +
                    ", 0.1% from " + (n01 > 0 ? std::to_string(static_cast<long>(n01)) : "not reached");
      }
    }
    const std::string figure = "thm-3.3.1-" + functions[f].name + ".svg";
    plot.save(ctx.artifact(figure));
    result.artifacts.push_back(figure);
    result.comparisons.push_back({functions[f].name + " (" + functions[f].description + ")",
                                  "volume(Err_n) -> 0 (Cor. 3.3.1)", "best variant " + best_line});
  }
  table.write(ctx.artifact("thm-3.3.1-curves.csv"));
  needed.write(ctx.artifact("thm-3.3.1-samples-needed.csv"));
  result.artifacts.insert(result.artifacts.begin(), {"thm-3.3.1-curves.csv", "thm-3.3.1-samples-needed.csv"});
  result.measured = {{"test_points", test_points}, {"budgets", budgets}, {"seed", ctx.seed}, {"runs", measured}};
  result.ours = std::to_string(runs) + " runs (" + std::to_string(functions.size()) +
                " functions x 3 variants): error at " + std::to_string(static_cast<long>(budgets.back())) +
                " samples is at most " + percent(worst_ratio) + " of the error at " +
                std::to_string(static_cast<long>(budgets.front()));
  result.details =
      "Each run is Algorithm 1 with N = 10, N_max = 50, affine local fits, coins 1/2 (3/4 towards positive leaves "
      "for the swept-cube distance, as §3.3.1 suggests). The misclassified share of B0 is estimated on fixed "
      "uniform test points per function. Criterion: in every run the error at the largest budget is at most a "
      "quarter of the error at the smallest.";
  if (not_decreasing.empty()) {
    result.verdict = Verdict::reproduced;
  } else {
    result.verdict = Verdict::deviates;
    result.reason = "error did not fall to a quarter in:";
    for (const auto& s : not_decreasing) result.reason += " " + s;
  }
  return result;
}

// The calls of `eval` on every point of `pts` (m coordinates each), repeated to at least
// `min_calls` calls: one contender of an interleaved timing (support/timing.hpp).
template <class Eval>
std::function<void()> query_loop(const std::vector<double>& pts, std::size_t m, std::size_t min_calls, Eval eval,
                                 double& sink, std::size_t& calls) {
  const std::size_t n = pts.size() / m;
  calls = (min_calls + n - 1) / n * n;
  return [&pts, m, n, eval, &sink, min_calls] {
    for (std::size_t done = 0; done < min_calls; done += n)
      for (std::size_t i = 0; i < n; ++i) sink += eval(&pts[i * m]);
  };
}

ClaimResult run_swept_cube(const ClaimContext& ctx) {
  const TestFunction& tf = test_function("swept-cube-3d", "swept-cube");
  const SweptCube direct = SweptCube::figure_3_3();
  const std::size_t samples = ctx.quick() ? 30000 : 300000, test_points = ctx.quick() ? 20000 : 1000000;
  Parameters p;
  p.positive_probability = tf.positive_probability;
  p.variant = SamplingVariant::spill;
  p.seed = support::derive_seed(ctx.seed, 0);
  Approximator a(tf.box, tf.function, Basis::affine(3), p);
  {
    support::Progress progress("swept-cube", samples, ctx.progress);
    while (a.sample_count() < samples) {
      const std::size_t before = a.sample_count();
      a.iterate();
      progress.advance(a.sample_count() - before);
    }
    progress.finish();
  }
  const CompiledApproximation c = compile(a, Provenance{"@swept-cube-3d"});
  const std::vector<double> pts = uniform_points(tf.box, test_points, support::derive_seed(ctx.seed, 1));
  std::vector<double> truth(test_points);
  for (std::size_t i = 0; i < test_points; ++i) truth[i] = direct(&pts[i * 3]);
  const SignAccuracy acc = measure(c, pts, truth);

  const std::vector<double> timing_pts(pts.begin(), pts.begin() + 3 * std::min<std::size_t>(test_points, 4096));
  // Both in 3 interleaved rounds of thread CPU time, the best round of each.
  double sink = 0;
  std::size_t compiled_calls = 0, direct_calls = 0;
  const std::vector<double> best = support::interleaved_cpu_seconds(
      3, {query_loop(timing_pts, 3, 2000000, [&](const double* x) { return c.evaluate(x); }, sink, compiled_calls),
          query_loop(timing_pts, 3, 20000, [&](const double* x) { return direct(x); }, sink, direct_calls)});
  if (sink == 12345.678) sink = 0;  // keeps the calls observable
  const double ns_compiled = 1e9 * best[0] / static_cast<double>(compiled_calls);
  const double ns_direct = 1e9 * best[1] / static_cast<double>(direct_calls);
  const double ratio = ns_direct / ns_compiled;

  ClaimResult r;
  render_3d_picture(zero_level_mesh(c, 20), tf.box, ctx.artifact("swept-cube.svg"));
  write_obj(zero_level_mesh(c, 64), ctx.artifact("swept-cube.obj"));
  support::CsvTable t({"quantity", "value"});
  t.add_row({"samples", static_cast<long long>(a.sample_count())});
  t.add_row({"leaves", static_cast<long long>(c.data().leaf_count())});
  t.add_row({"depth", static_cast<long long>(c.depth())});
  t.add_row({"cube_poses", static_cast<long long>(direct.poses.size())});
  t.add_row({"ns_per_query_compiled", ns_compiled});
  t.add_row({"ns_per_query_direct", ns_direct});
  t.add_row({"speed_ratio", ratio});
  t.add_row({"misclassified", acc.misclassified()});
  t.write(ctx.artifact("swept-cube.csv"));
  r.artifacts = {"swept-cube.csv", "swept-cube.svg", "swept-cube.obj"};
  r.comparisons = {
      {"time per query of the approximation (thread CPU time)", "4 µs (§5.1.2, 2010 machine)", support::format_measured(ns_compiled) + " ns"},
      {"speed-up over direct evaluation", "2,000x (§5.1.2: distance to the robot's leg polyhedra)", support::format_measured(ratio) + "x (direct: " + support::format_measured(ns_direct) +
                                                        " ns for " + std::to_string(direct.poses.size()) + " exact cube distances)"},
      {"misclassified share of B0", "not stated (figure only)", percent(acc.misclassified()) + " on " +
                                                                    std::to_string(test_points) + " test points"}};
  r.measured = {{"seed", ctx.seed},
                {"samples", a.sample_count()},
                {"leaves", c.data().leaf_count()},
                {"depth", c.depth()},
                {"ns_per_query_compiled", ns_compiled},
                {"ns_per_query_direct", ns_direct},
                {"speed_ratio", ratio},
                {"accuracy", acc.to_json()}};
  r.ours = support::format_measured(ns_compiled) + " ns per query, " + support::format_measured(ratio) +
           "x faster than direct evaluation, " + percent(acc.misclassified()) + " misclassified";
  r.details =
      "The swept cube is our reading of Fig. 3.3 (docs/approx.md): a cube of side 0.4 along 201 poses of an arc "
      "with a vertical wave and a turning orientation, tau = 0.05. Direct evaluation computes the closed-form "
      "distance to every pose (a few ns each); the thesis's 2,000x of §5.1.2 is against distances to the "
      "polyhedra of the robot's legs along their trajectories, a far costlier baseline, and on a 2010 machine. "
      "Verdict: reproduced when the speed-up reaches the thesis's 2,000x with under 1% of B0 misclassified; "
      "otherwise deviates, with the measured factor. Timings are thread CPU time (the machine is shared).";
  const bool fast = ratio >= 2000, accurate = acc.misclassified() < 0.01;
  r.verdict = fast && accurate ? Verdict::reproduced : Verdict::deviates;
  if (!fast)
    r.reason = "speed-up " + support::format_measured(ratio) + "x, not 2,000x: a query takes " +
               support::format_measured(ns_compiled) + " ns (thesis: 4 µs), but our direct evaluation (201 closed-form cube "
               "distances) is far cheaper than the thesis's polyhedral leg distances. ";
  if (!accurate) r.reason += "misclassified share " + percent(acc.misclassified()) + " is not below 1%.";
  return r;
}

}  // namespace

std::vector<support::Claim> claims() {
  return {
      {"thm-3.3.1", "§3.3.5, Thm. 3.3.1 and Cor. 3.3.1", "convergence of the sign approximation",
       "The Lebesgue measure of the misclassified set Err_n tends to 0 as the number of iterations grows, for the "
       "default algorithm and (with small changes to the proof) its sampling variants.",
       run_convergence},
      {"swept-cube", "§3.3, Fig. 3.3; §5.1.2", "implicit swept-cube approximation and its query speed",
       "Fig. 3.3 approximates the sign of C(x) = min_i dist(x, c_i) - tau for a swept cube; an approximation of "
       "this kind is evaluated in 4 µs, about 2,000 times faster than the direct evaluation (§5.1.2).",
       run_swept_cube},
  };
}

}  // namespace footlab::planners::approx
