#include "planners/feasibility/claims.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "planners/approx/accuracy.hpp"
#include "planners/approx/format.hpp"
#include "planners/feasibility/build.hpp"
#include "planners/feasibility/executed_walk.hpp"
#include "planners/feasibility/figures.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "planners/feasibility/region.hpp"
#include "planners/feasibility/steer.hpp"
#include "support/cpu_time.hpp"
#include "support/csv.hpp"
#include "support/files.hpp"
#include "support/rng.hpp"

namespace footlab::planners::feasibility {

namespace {

using support::ClaimContext;
using support::ClaimResult;
using support::Verdict;

// The scales: quick runs in well under a minute on 2 cores, full is our target's.
// Full: what fits in 10 minutes on 2 cores with the default target, terms (0.57 ms of CPU per
// sample, 2026-12-17: 2,000,000 samples took 1,144 s of CPU, 628 s on two idle cores; 1,800,000
// leave 5 % for the rest of the machine; docs/feasibility.md).
std::size_t build_samples(const ClaimContext& c) { return c.quick() ? 8000 : 1800000; }
std::size_t test_points(const ClaimContext& c) { return c.quick() ? 20000 : 349559; }
std::size_t region_pairs(const ClaimContext& c) { return c.quick() ? 2000 : 10000; }
double steer_seconds(const ClaimContext& c) { return c.quick() ? 60 : 600; }

std::string num(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}
std::string percent(double share) { return num(100 * share, 4) + "%"; }

const StepEvaluator& evaluator() {
  static const StepEvaluator e(robot::default_robot());
  return e;
}

// One build per (scale, seed) and process, shared by the claims that need it.
const BuildResult& shared_build(const ClaimContext& ctx) {
  static std::mutex mutex;
  static std::map<std::pair<std::size_t, std::uint64_t>, std::unique_ptr<BuildResult>> builds;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = builds[{build_samples(ctx), ctx.seed}];
  if (!slot) {
    BuildOptions o;
    o.samples = build_samples(ctx);
    o.seed = ctx.seed;
    o.jobs = ctx.jobs;
    o.progress = ctx.progress;
    o.replicas = ctx.replicas;
    slot = std::make_unique<BuildResult>(build_approximation(evaluator(), o));
  }
  return *slot;
}

ClaimResult run_accuracy(const ClaimContext& ctx) {
  const BuildResult& b = shared_build(ctx);
  approx::save(b.approximation, ctx.artifact("FEAS.bin"));
  const std::size_t n = test_points(ctx);
  const std::vector<double> pts = approx::uniform_points(parameter_box(), n, support::derive_seed(ctx.seed, 77));
  const std::vector<double> truth = support::map_items<double>(ctx, "feasibility-approx: f_sigma", n, [&](std::size_t i) {
    return sign_of(evaluator().evaluate(step_of(&pts[4 * i])).f_sigma);
  });
  approx::SignAccuracy acc;
  for (std::size_t i = 0; i < n; ++i) acc.add(truth[i], b.approximation.evaluate(&pts[4 * i]));
  const double ppv = acc.positive_predictive_value(), npv = acc.negative_predictive_value();
  const double recall = 1 - acc.false_negative_rate();
  support::CsvTable table({"truth", "approximation_positive", "approximation_negative"});
  table.add_row({std::string("feasible"), static_cast<long long>(acc.true_positive), static_cast<long long>(acc.false_negative)});
  table.add_row({std::string("infeasible"), static_cast<long long>(acc.false_positive), static_cast<long long>(acc.true_negative)});
  table.write(ctx.artifact("confusion.csv"));
  // §3.4.2's argument for dropping the orientations (Fig. 3.6).
  const OrientationStudy study =
      orientation_contours(evaluator(), {0, 0.19, 0}, ctx.quick() ? 0.02 : 0.01, ctx.jobs, ctx.artifact("fig-3.6.svg"));
  double worst_difference = 0;
  for (std::size_t i = 1; i < study.area.size(); ++i) worst_difference = std::max(worst_difference, study.difference[i]);
  ClaimResult r;
  r.artifacts = {"FEAS.bin", "confusion.csv", "fig-3.6.svg"};
  r.measured = acc.to_json();
  r.measured["orientations"] = study.to_json();
  r.measured["build"] = b.stats.to_json();
  r.measured["recall"] = recall;
  r.measured["function"] = function_name(BuildOptions{}.target);
  r.comparisons = {
      {"test points", "349,559", std::to_string(n)},
      {"truly feasible / infeasible", "8,607 / 340,952",
       std::to_string(acc.true_positive + acc.false_negative) + " / " + std::to_string(acc.true_negative + acc.false_positive)},
      {"TP / FN / FP / TN", "8,278 / 329 / 90 / 340,862",
       std::to_string(acc.true_positive) + " / " + std::to_string(acc.false_negative) + " / " +
           std::to_string(acc.false_positive) + " / " + std::to_string(acc.true_negative)},
      {"correct when \"feasible\" (PPV)", "98.8% (8,278 / 8,368 = 98.9%)", percent(ppv)},
      {"correct when \"infeasible\" (NPV)", "99.9%", percent(npv)},
      {"recall", "96.2% (not discussed)", percent(recall)},
      {"build samples", "2,672,928", std::to_string(b.stats.samples)},
      {"function learnt", "sign(f_sigma)", function_name(BuildOptions{}.target)},
      {"landing area change for orientations in [-5, 5] deg (Fig. 3.6)", "slight",
       num(1e4 * worst_difference, 3) + " of " + num(1e4 * study.area[0], 3) + " cm^2 at most"}};
  r.ours = "PPV " + percent(ppv) + ", NPV " + percent(npv) + ", recall " + percent(recall) + " on " + std::to_string(n) +
           " points, " + std::to_string(b.stats.samples) + " samples";
  const bool thesis_level = ppv >= 0.988 && npv >= 0.999;
  r.verdict = thesis_level ? Verdict::reproduced : Verdict::deviates;
  if (!thesis_level)
    r.reason = "below the thesis's rates at this sample budget: correct when \"feasible\" " + percent(ppv) +
               " (thesis 98.8%), when \"infeasible\" " + percent(npv) + " (thesis 99.9%)";
  const auto met = [](bool ok) { return std::string(ok ? "met" : "not met"); };
  r.details = "Our goals: PPV >= 99.5% " + met(ppv >= 0.995) + ", NPV >= 99.95% " + met(npv >= 0.9995) +
              ", recall >= 98% " + met(recall >= 0.98) +
              ". The box is x in [-0.25, 0.25] m, y in [0.16, 0.29] m for both the start and the landing; " +
              percent(b.stats.positive_share) + " of the build's samples are feasible (thesis: 2.5% of its test points).";
  return r;
}

ClaimResult run_speedup(const ClaimContext& ctx) {
  const BuildResult& b = shared_build(ctx);
  const std::size_t steps = ctx.quick() ? 100 : 1000, queries = ctx.quick() ? 1000000 : 10000000;
  const std::vector<double> pts = approx::uniform_points(parameter_box(), steps, support::derive_seed(ctx.seed, 91));
  const std::vector<double> q = approx::uniform_points(parameter_box(), 4096, support::derive_seed(ctx.seed, 92));
  // The same steps and queries timed in interleaved rounds (thread CPU time), the best round of
  // each kept: a slow spell of a shared machine falls on both alike and is not taken for a cost.
  constexpr int kRounds = 5;
  double f_sigma_s = 1e300, query_s = 1e300, sink = 0;
  for (int round = 0; round < kRounds; ++round) {
    double t0 = support::thread_cpu_seconds();
    for (std::size_t i = 0; i < steps; ++i) sink += evaluator().evaluate(step_of(&pts[4 * i])).f_sigma > 0;
    f_sigma_s = std::min(f_sigma_s, (support::thread_cpu_seconds() - t0) / static_cast<double>(steps));
    t0 = support::thread_cpu_seconds();
    for (std::size_t i = 0; i < queries; ++i) sink += b.approximation.evaluate(&q[4 * (i & 4095)]);
    query_s = std::min(query_s, (support::thread_cpu_seconds() - t0) / static_cast<double>(queries));
  }
  const double ratio = f_sigma_s / query_s;
  ClaimResult r;
  r.measured = {{"f_sigma_s", f_sigma_s}, {"query_s", query_s}, {"ratio", ratio}, {"checksum", sink},
                {"steps_timed", steps}, {"queries_timed", queries}, {"rounds", kRounds}, {"threads", 1}};
  r.comparisons = {{"query time", "9 us", num(query_s * 1e9, 3) + " ns"},
                   {"f_sigma of one step", "~0.4 s (§3.4.2)", num(f_sigma_s * 1e3, 3) + " ms"},
                   {"speed-up", "~40,000x", num(ratio, 3) + "x"}};
  r.ours = num(query_s * 1e9, 3) + " ns per query, " + num(ratio, 3) + "x faster than f_sigma (" +
           num(f_sigma_s * 1e3, 3) + " ms)";
  r.verdict = query_s <= 9e-6 && ratio >= 4e4 ? Verdict::reproduced : Verdict::deviates;
  if (r.verdict != Verdict::reproduced)
    r.reason = "the ratio is below 40,000x: our f_sigma takes " + num(f_sigma_s * 1e3, 3) +
               " ms, not 0.4 s, so the same query time gives a smaller ratio";
  r.details = "Thread CPU time on one thread, the best of " + std::to_string(kRounds) +
              " interleaved rounds of the same steps and queries (timing targets: bench_planners_feasibility). "
              "Goal: <= 50 ns per query.";
  return r;
}

ClaimResult run_offline(const ClaimContext& ctx) {
  const BuildResult& b = shared_build(ctx);
  ClaimResult r;
  r.measured = b.stats.to_json();
  r.measured["threads"] = ctx.jobs;
  r.measured["seconds_per_sample"] = b.stats.seconds / static_cast<double>(b.stats.samples);
  r.comparisons = {{"samples", "2,672,928", std::to_string(b.stats.samples)},
                   {"build time", "11 days (Pentium 3.4 GHz)", num(b.stats.seconds, 4) + " s on " + std::to_string(ctx.jobs) + " threads"},
                   {"build CPU time", "-", num(b.stats.cpu_seconds, 4) + " s (this process, all threads)"},
                   {"time per sample", "0.36 s", num(1e3 * b.stats.seconds / static_cast<double>(b.stats.samples), 3) + " ms"},
                   {"leaves", "-", std::to_string(b.approximation.data().leaf_count())}};
  r.ours = std::to_string(b.stats.samples) + " samples in " + num(b.stats.seconds, 4) + " s";
  // Our goal, 10 minutes, judged on the CPU time per thread: what the build takes when its
  // threads have their cores, whatever else a shared machine runs (the wall time is shown).
  const double per_thread = b.stats.cpu_seconds / std::max(1, ctx.jobs);
  r.comparisons.push_back({"build CPU time per thread (our goal: 10 minutes)", "-", num(per_thread, 4) + " s"});
  r.measured["cpu_seconds_per_thread"] = per_thread;
  r.verdict = per_thread <= 600 ? Verdict::reproduced : Verdict::deviates;
  if (r.verdict != Verdict::reproduced)
    r.reason = "the build took " + num(per_thread, 4) + " s of CPU per thread on " + std::to_string(ctx.jobs) +
               " threads, more than our 10-minute goal";
  r.details = "Resumable: `footlab feasibility build` keeps an evaluation journal; a rerun replays it. The verdict "
              "reads the CPU time per thread, which the machine's load does not change; the wall time is beside it.";
  return r;
}

ClaimResult run_region(const ClaimContext& ctx) {
  const BuildResult& b = shared_build(ctx);
  const RegionResult found = find_region(b.approximation);
  ClaimResult r;
  if (!found.found) {
    r.verdict = Verdict::failed;
    r.reason = "no symmetric region on which the approximation is positive";
    r.ours = "no region";
    return r;
  }
  const Region& R = found.region;
  support::write_file_atomic(ctx.artifact("REGION.json"), R.to_json().dump(1) + "\n");
  const std::size_t n = region_pairs(ctx);
  std::vector<double> pts(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    support::Rng rng(support::derive_seed(ctx.seed, 5000 + i));
    const Eigen::Vector2d a = R.uniform_point(rng), c = R.uniform_point(rng);
    pts[4 * i] = a.x(), pts[4 * i + 1] = a.y(), pts[4 * i + 2] = c.x(), pts[4 * i + 3] = c.y();
  }
  const std::vector<double> f = support::map_items<double>(ctx, "feasibility-region: f_sigma", n, [&](std::size_t i) {
    return evaluator().evaluate(step_of(&pts[4 * i])).f_sigma;
  });
  std::size_t feasible = 0;
  double worst = std::numeric_limits<double>::infinity();
  for (double v : f) feasible += v > 0, worst = std::min(worst, v);
  // Symmetry about the y-axis: the mirror of every vertex is a vertex.
  bool symmetric = true;
  for (const auto& v : R.vertices) {
    bool found_mirror = false;
    for (const auto& w : R.vertices) found_mirror = found_mirror || (w.x() == -v.x() && w.y() == v.y());
    symmetric = symmetric && found_mirror;
  }
  draw_region(b.approximation, R, ctx.artifact("fig-3.7.svg"));
  const double share = static_cast<double>(feasible) / static_cast<double>(n);
  r.artifacts = {"REGION.json", "fig-3.7.svg"};
  r.measured = {{"region", R.to_json()}, {"pairs", n}, {"feasible", feasible}, {"share", share},
                {"min_f_sigma", worst}, {"symmetric", symmetric}, {"candidates_tested", found.candidates_tested}};
  r.comparisons = {{"region", "a convex polygon, symmetric about the y-axis (Fig. 3.7)",
                    std::to_string(R.vertices.size()) + " vertices, " + num(R.area() * 1e4, 4) + " cm^2"},
                   {"steps start and land in it: feasible", "all (the defining property)",
                    std::to_string(feasible) + " / " + std::to_string(n)}};
  r.ours = std::to_string(feasible) + " / " + std::to_string(n) + " region-to-region steps feasible, min f_sigma " + num(worst, 3);
  r.verdict = feasible == n && symmetric ? Verdict::reproduced : Verdict::failed;
  if (r.verdict != Verdict::reproduced) r.reason = symmetric ? "some region-to-region steps are infeasible" : "not symmetric";
  return r;
}

// One steering mechanism on the claim's stream, and the independent check of what it executed:
// the steps read back from the samples of its walk (executed_walk.hpp), f_sigma evaluated again.
struct SteeringRun {
  SteerResult result;
  WalkCheck walked;
  double difference = 0;  // between the walked steps and the mechanism's list
  support::Json to_json() const {
    support::Json doc = result.to_json();
    doc.erase("steps");
    doc["as_walked"] = walked.to_json();
    doc["as_walked"]["largest_difference_from_executed"] = difference;
    return doc;
  }
};

SteeringRun run_steering(const ClaimContext& ctx, const approx::CompiledApproximation& f, const Stream& stream,
                         Mechanism mechanism) {
  SteerOptions o;
  o.mechanism = mechanism;
  o.jobs = ctx.jobs;
  SteeringRun run;
  run.result = steer(f, evaluator(), stream, o);
  if (run.result.steps.empty()) return run;
  const robot::Robot& robot = evaluator().robot();
  const preview::PreviewGenerator generator(robot);
  const preview::PreviewWalk walk = executed_walk(robot, generator, run.result);
  run.walked = check_walk(evaluator(), walk.samples, ctx.jobs);
  run.difference = largest_difference(run.walked.steps, run.result.steps);
  support::Json doc = run.result.to_json();
  doc["as_walked"] = run.walked.to_json();
  support::write_file_atomic(ctx.artifact(std::string("steer-") + mechanism_name(mechanism) + ".json"), doc.dump(1) + "\n");
  return run;
}

std::string pair_text(std::size_t thesis, std::size_t verified) {
  return std::to_string(thesis) + " / " + std::to_string(verified);
}

ClaimResult run_gamepad(const ClaimContext& ctx) {
  const BuildResult& b = shared_build(ctx);
  const Stream stream = scripted_stream(steer_seconds(ctx), support::derive_seed(ctx.seed, 33));
  support::write_file_atomic(ctx.artifact("STREAM.json"), stream_json(stream).dump() + "\n");
  const SteeringRun t = run_steering(ctx, b.approximation, stream, Mechanism::thesis);
  const SteeringRun v = run_steering(ctx, b.approximation, stream, Mechanism::verified);
  const SteerResult &ts = t.result, &vs = v.result;
  const VerificationStats& vv = vs.verification;
  const double mean_evaluations =
      static_cast<double>(vv.evaluations) / static_cast<double>(std::max<std::size_t>(vv.boundaries_with_candidate, 1));
  ClaimResult r;
  r.artifacts = {"STREAM.json"};
  for (const SteeringRun* run : {&t, &v})
    if (!run->result.steps.empty()) r.artifacts.push_back(std::string("steer-") + mechanism_name(run->result.mechanism) + ".json");
  r.measured = {{"thesis", t.to_json()}, {"verified", v.to_json()}};
  r.comparisons = {
      {"requests filtered (every 20 ms)", "minutes of teleoperation", std::to_string(ts.requests)},
      {"judged feasible (thesis's mechanism / verified)", "-", pair_text(ts.judged_feasible, vs.judged_feasible)},
      {"requests turned into the approximation's domain (thesis's / verified)", "-",
       pair_text(ts.turned_into_domain, vs.turned_into_domain)},
      {"requests judged from outside the domain (thesis's / verified)", "0 (our target: the robot never stranded)",
       pair_text(ts.out_of_domain, vs.out_of_domain)},
      {"steps executed (thesis's / verified)", "-", pair_text(ts.steps.size(), vs.steps.size())},
      {"idle step periods (thesis's / verified)", "-", pair_text(ts.idle_periods, vs.idle_periods)},
      {"executed steps infeasible by f_sigma, re-checked on the walk (thesis's / verified)",
       "not measured (the robot fell sometimes)", pair_text(t.walked.infeasible, v.walked.infeasible)},
      {"verified: candidates vetoed / fallbacks used / stood", "-",
       std::to_string(vv.vetoed_candidates) + " / " + std::to_string(vv.fallbacks_used) + " / " + std::to_string(vv.all_rejected)},
      {"verified: f_sigma per boundary (max, mean; budget)", "-",
       std::to_string(vv.max_evaluations) + ", " + num(mean_evaluations, 3) + "; " + std::to_string(vv.budget)},
      {"verified: time per boundary (max CPU, max wall) vs the step period", "-",
       num(1e3 * vv.max_cpu_seconds, 3) + " ms, " + num(1e3 * vv.max_wall_seconds, 3) + " ms of " +
           num(1e3 * vs.step_period, 3) + " ms"}};
  r.ours = "verified: " + std::to_string(vs.steps.size()) + " steps, " + std::to_string(v.walked.infeasible) +
           " infeasible by f_sigma; thesis's mechanism: " + std::to_string(ts.steps.size()) + " steps, " +
           std::to_string(t.walked.infeasible) + " infeasible";
  // The verdict is on the verified mechanism, from the check of its walk; that check must have
  // found the very steps the mechanism executed.
  const bool consistent = v.walked.steps.size() == vs.steps.size() && v.difference <= 1e-9;
  if (vs.steps.empty()) {
    r.verdict = Verdict::failed;
    r.reason = "the verified mechanism executed no step";
  } else if (!consistent) {
    r.verdict = Verdict::failed;
    r.reason = "the steps read back from the walk are not the executed ones";
  } else if (ts.out_of_domain + vs.out_of_domain > 0) {
    r.verdict = Verdict::failed;
    r.reason = "requests were judged from outside the approximation's domain";
  } else if (v.walked.infeasible > 0) {
    r.verdict = Verdict::failed;
    r.reason = std::to_string(v.walked.infeasible) + " steps executed by the verified mechanism are infeasible by f_sigma";
  } else {
    r.verdict = Verdict::reproduced;
  }
  r.details =
      "Both mechanisms filter every request by the approximation. The thesis's (Fig. 3.9) executes the last request "
      "judged feasible at each boundary; footlab's verified mechanism first verifies it by the true f_sigma of its "
      "isolated step with its orientations (which the approximation ignores, §3.4.2), and if it fails walks back "
      "through the period's earlier requests judged feasible, most recent first, within " +
      std::to_string(vv.budget) +
      " f_sigma evaluations, else stands. The count of infeasible steps is not the mechanisms' own: the steps are read "
      "back from the footprints of the generated walk's 5 ms samples and f_sigma is evaluated again.";
  return r;
}

}  // namespace

std::vector<support::Claim> claims() {
  return {
      {"feasibility-approx", "§3.5.1", "accuracy of the step feasibility approximation",
       "98.8% of the \"feasible\" answers and 99.9% of the \"infeasible\" ones are right (349,559 points)", run_accuracy},
      {"feasibility-speedup", "§3.5.1", "query time of the approximation",
       "instantiated in 9 us: the verification time divided by about 40,000", run_speedup},
      {"feasibility-offline", "§3.5.1", "offline cost of the approximation",
       "11 days on a Pentium 3.4 GHz, 2,672,928 samples", run_offline},
      {"feasibility-region", "§3.5.2, Fig. 3.7", "the linear feasibility region",
       "a convex polygon inside the positive samples, symmetric about the y-axis, whatever the previous step", run_region},
      {"gamepad-steering", "§3.5.3, Fig. 3.9", "steering with a gamepad",
       "requests every 20 ms filtered by the approximation; the last feasible one is executed", run_gamepad},
  };
}

}  // namespace footlab::planners::feasibility
