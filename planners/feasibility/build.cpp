#include "planners/feasibility/build.hpp"

#include <chrono>
#include <ctime>
#include <cstring>
#include <memory>
#include <string>

#include "planners/approx/approximator.hpp"
#include "planners/feasibility/journal.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "support/error.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"

namespace footlab::planners::feasibility {

BuildResult build_approximation(const StepEvaluator& evaluator, const BuildOptions& o) {
  approx::Parameters p;
  p.samples_per_visit = o.samples_per_visit;
  p.max_samples_per_fit = o.max_samples_per_fit;
  p.seed = o.seed;
  p.fit_one_signed = o.fit_one_signed;
  p.drop_positive_blocks = o.drop_positive_blocks;
  approx::validate(p, "build parameters");
  const approx::Box box = parameter_box();
  const std::size_t m = box.dimension();
  // V values per sample: C itself, or its kTermCount components (BuildTarget::terms).
  const std::size_t V = o.target == BuildTarget::terms ? kTermCount : 1;
  const auto values_at = [&](const double* x, double* out) {
    const wpg::Feasibility f = evaluator.evaluate(step_of(x));
    if (V == 1)
      out[0] = target_value(o.target, f, evaluator.margins());
    else
      target_components(f, evaluator.margins(), out);
  };
  const auto value = [&](const double* x) {
    return target_value(o.target, evaluator.evaluate(step_of(x)), evaluator.margins());
  };
  const approx::Basis basis = approx::Basis::named(o.basis, m, "--basis");
  approx::Approximator a(box, value, basis, p);
  const support::Replicas replicas = o.replicas.share ? o.replicas : support::local_replicas(o.jobs);
  std::unique_ptr<EvaluationJournal> journal;
  if (!o.journal.empty() && replicas.root) {
    support::Json parameters = {{"box", approx::format_box(box)}, {"seed", o.seed}, {"N", o.samples_per_visit},
                                      {"N_max", o.max_samples_per_fit}, {"function", function_name(o.target)},
                                      {"robot", evaluator.robot().source}};
    // The basis changes the points asked for; named only when not the default, so that the
    // journals of affine builds keep their parameters line.
    if (!basis.is_affine()) parameters["basis"] = basis.name();
    journal = std::make_unique<EvaluationJournal>(o.journal, m, parameters.dump(), V);
  }
  BuildStats r;
  // The V values of a sample travel as their 8 V bytes (every copy runs on the same kind of
  // machine), so that every copy holds the same doubles. The root replays what its journal
  // holds, which is a prefix of the visit, and tells the other copies; the rest is shared, and
  // every value of the visit ends up on every copy.
  const std::size_t bytes_per_sample = V * sizeof(double);
  const auto encode = [&](const double* v) { return std::string(reinterpret_cast<const char*>(v), bytes_per_sample); };
  const auto batch = [&](const double* xs, std::size_t count, double* out) {
    std::string replayed;
    std::vector<double> v(V);
    for (; journal && replayed.size() < count * bytes_per_sample &&
           journal->replay(xs + replayed.size() / bytes_per_sample * m, v.data());)
      replayed += encode(v.data());
    replayed = replicas.from_root(replayed);
    const std::size_t done = replayed.size() / bytes_per_sample;
    std::memcpy(out, replayed.data(), done * bytes_per_sample);
    r.replayed += done;
    std::vector<std::size_t> todo;
    for (std::size_t k = done; k < count; ++k) todo.push_back(k);
    replicas.share("feasibility build: f_sigma", todo,
                   [&](std::size_t k) {
                     std::vector<double> w(V);
                     values_at(xs + k * m, w.data());
                     return encode(w.data());
                   },
                   [&](std::size_t k, const std::string& bytes) {
                     ensure(bytes.size() == bytes_per_sample, "feasibility build: a sample's values are not 8 V bytes");
                     std::memcpy(out + k * V, bytes.data(), bytes_per_sample);
                   });
    for (std::size_t k : todo) {
      ++r.evaluated;
      if (journal) journal->append(xs + k * m, out + k * V);
    }
  };
  if (V == 1)
    a.set_batch_function(batch);
  else
    a.set_component_function(V, batch);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  {
    support::Progress progress("feasibility build", o.samples, o.progress && replicas.root);
    while (a.sample_count() < o.samples) {
      const std::size_t before = a.sample_count();
      a.iterate();
      progress.advance(a.sample_count() - before);
    }
    progress.finish();
  }
  a.fit_one_signed_leaves();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  r.samples = a.sample_count();
  r.iterations = a.iterations();
  r.positive_leaves = a.leaf_count(approx::LeafKind::positive);
  r.negative_leaves = a.leaf_count(approx::LeafKind::negative);
  r.frontier_leaves = a.leaf_count(approx::LeafKind::frontier);
  std::size_t positive = 0;
  for (double v : a.sample_values()) positive += v > 0;
  r.positive_share = static_cast<double>(positive) / static_cast<double>(r.samples);
  approx::Provenance prov;
  prov.function = function_name(o.target) + " of isolated steps (footlab feasibility)";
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
          {"seconds", seconds},
          {"cpu_seconds", cpu_seconds}};
}

}  // namespace footlab::planners::feasibility
