#include "planners/feasibility/build.hpp"

#include <chrono>
#include <memory>
#include <sstream>
#include <string>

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
  const support::Replicas replicas = o.replicas.share ? o.replicas : support::local_replicas(o.jobs);
  std::unique_ptr<EvaluationJournal> journal;
  if (!o.journal.empty() && replicas.root) {
    const support::Json parameters = {{"box", approx::format_box(box)}, {"seed", o.seed}, {"N", o.samples_per_visit},
                                      {"N_max", o.max_samples_per_fit}, {"function", "sign(f_sigma)"},
                                      {"robot", evaluator.robot().source}};
    journal = std::make_unique<EvaluationJournal>(o.journal, m, parameters.dump());
  }
  BuildStats r;
  // The root replays what its journal holds and tells the other copies ("index value" lines);
  // the rest is shared, and every value of the visit ends up on every copy.
  a.set_batch_function([&](const double* xs, std::size_t count, double* out) {
    std::string replayed;
    for (std::size_t s = 0; journal && s < count; ++s) {
      double value = 0;
      if (!journal->replay(xs + s * m, value)) break;
      replayed += std::to_string(s) + ' ' + std::to_string(value) + '\n';
    }
    std::istringstream lines(replicas.from_root(replayed));
    std::vector<char> missing(count, 1);
    std::size_t s = 0;
    for (double value = 0; lines >> s >> value;) out[s] = value, missing[s] = 0, ++r.replayed;
    std::vector<std::size_t> todo;
    for (std::size_t k = 0; k < count; ++k)
      if (missing[k]) todo.push_back(k);
    replicas.share("feasibility build: f_sigma", todo,
                   [&](std::size_t k) { return std::string(sign(xs + k * m) > 0 ? "+" : "-"); },
                   [&](std::size_t k, const std::string& bytes) { out[k] = bytes == "+" ? 1.0 : -1.0; });
    for (std::size_t k : todo) {
      ++r.evaluated;
      if (journal) journal->append(xs + k * m, out[k]);
    }
  });
  const auto start = std::chrono::steady_clock::now();
  {
    support::Progress progress("feasibility build", o.samples, o.progress && replicas.root);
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
