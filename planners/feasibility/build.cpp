#include "planners/feasibility/build.hpp"

#include <chrono>
#include <memory>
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
  // A value (a sign) travels as one character. The root replays what its journal holds, which
  // is a prefix of the visit, and tells the other copies; the rest is shared, and every value of
  // the visit ends up on every copy.
  const auto encode = [](double value) { return value > 0 ? '+' : '-'; };
  const auto decode = [](char c) { return c == '+' ? 1.0 : -1.0; };
  a.set_batch_function([&](const double* xs, std::size_t count, double* out) {
    std::string replayed;
    for (double value = 0; journal && replayed.size() < count && journal->replay(xs + replayed.size() * m, value);)
      replayed += encode(value);
    replayed = replicas.from_root(replayed);
    for (std::size_t k = 0; k < replayed.size(); ++k) out[k] = decode(replayed[k]);
    r.replayed += replayed.size();
    std::vector<std::size_t> todo;
    for (std::size_t k = replayed.size(); k < count; ++k) todo.push_back(k);
    replicas.share("feasibility build: f_sigma", todo,
                   [&](std::size_t k) { return std::string(1, encode(sign(xs + k * m))); },
                   [&](std::size_t k, const std::string& bytes) { out[k] = decode(bytes.at(0)); });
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
