#include "planners/feasibility/build.hpp"

#include <chrono>
#include <memory>

#include "planners/approx/approximator.hpp"
#include "planners/feasibility/journal.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"

namespace footlab::planners::feasibility {

BuildResult build_approximation(const StepEvaluator& evaluator, const BuildOptions& o) {
  approx::Parameters p;
  p.samples_per_visit = o.samples_per_visit;
  p.max_samples_per_fit = o.max_samples_per_fit;
  p.seed = o.seed;
  approx::validate(p, "build parameters");
  const approx::Box box = parameter_box();
  const std::size_t m = box.dimension();
  auto sign = [&](const double* x) { return sign_of(evaluator.evaluate(step_of(x)).f_sigma); };
  approx::Approximator a(box, sign, approx::Basis::affine(m), p);
  std::unique_ptr<EvaluationJournal> journal;
  if (!o.journal.empty()) {
    const support::Json parameters = {{"box", approx::format_box(box)}, {"seed", o.seed}, {"N", o.samples_per_visit},
                                      {"N_max", o.max_samples_per_fit}, {"function", "sign(f_sigma)"},
                                      {"robot", evaluator.robot().source}};
    journal = std::make_unique<EvaluationJournal>(o.journal, m, parameters.dump());
  }
  BuildStats r;
  a.set_batch_function([&](const double* xs, std::size_t count, double* out) {
    std::vector<char> missing(count, 1);
    for (std::size_t s = 0; journal && s < count; ++s)
      if (journal->replay(xs + s * m, out[s])) missing[s] = 0, ++r.replayed;
    support::parallel_for(count, o.jobs, [&](std::size_t s) {
      if (missing[s]) out[s] = sign(xs + s * m);
    });
    for (std::size_t s = 0; s < count; ++s)
      if (missing[s]) {
        ++r.evaluated;
        if (journal) journal->append(xs + s * m, out[s]);
      }
  });
  const auto start = std::chrono::steady_clock::now();
  {
    support::Progress progress("feasibility build", o.samples, o.progress);
    while (a.sample_count() < o.samples) {
      const std::size_t before = a.sample_count();
      a.iterate();
      progress.advance(a.sample_count() - before);
    }
    progress.finish();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.samples = a.sample_count();
  r.iterations = a.iterations();
  r.positive_leaves = a.leaf_count(approx::LeafKind::positive);
  r.negative_leaves = a.leaf_count(approx::LeafKind::negative);
  r.frontier_leaves = a.leaf_count(approx::LeafKind::frontier);
  std::size_t positive = 0;
  for (double v : a.sample_values()) positive += v > 0;
  r.positive_share = static_cast<double>(positive) / static_cast<double>(r.samples);
  approx::Provenance prov;
  prov.function = "sign(f_sigma) of isolated steps (footlab feasibility)";
  return {approx::compile(a, prov), r};
}

support::Json BuildStats::to_json() const {
  return {{"samples", samples},
          {"evaluated", evaluated},
          {"replayed", replayed},
          {"iterations", iterations},
          {"positive_leaves", positive_leaves},
          {"negative_leaves", negative_leaves},
          {"frontier_leaves", frontier_leaves},
          {"positive_share_of_samples", positive_share},
          {"seconds", seconds}};
}

}  // namespace footlab::planners::feasibility
