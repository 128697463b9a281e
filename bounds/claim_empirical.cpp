// Claim thm-4.3.1-empirical: Theorem 4.3.1 against the true displacements of the leg of
// Fig. 4.8 at random configurations and perturbations.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bounds/claims.hpp"
#include "bounds/empirical.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/text.hpp"

namespace footlab::bounds {

// The parameters of the empirical checks: §4.3.5's standard values except lambda_max, whose
// printed value pi/3 = lambda_min would fix the leg length (no configuration could move along
// L). We take lambda_max = 5 pi/6, a knee bent by at least 30 degrees, as in walking; the
// check needs a non-degenerate range, not a particular one (docs/bounds.md).
Parameters empirical_parameters() {
  Parameters p;
  p.lambda_max = 5 * kPi / 6;
  return p;
}

namespace {

// A violation: the displacement exceeds the bound by more than rounding.
bool exceeds(double displacement, double bound) { return displacement > bound * (1 + 1e-9) + 1e-12; }

std::string describe_sample(const EmpiricalSample& e) {
  const Perturbation& s = e.perturbation;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "L = (%.6f, %.6f, %.6f), theta = %.6f, dL = (%.3g, %.3g, %.3g) (|dL| = %.4g), dtheta = %.4g: "
                "displacement %.6g m (sphere %d), proof bound %.6g m, printed bound %.6g m",
                s.from.L.x(), s.from.L.y(), s.from.L.z(), s.from.theta, s.dL.x(), s.dL.y(), s.dL.z(), s.dL.norm(),
                s.dtheta, e.displacement, e.sphere, e.proof.bound, e.printed.bound);
  return buf;
}

support::ClaimResult run_empirical(const support::ClaimContext& ctx) {
  const Parameters p = empirical_parameters();
  EmpiricalSettings settings;
  settings.samples = ctx.quick() ? 10000 : 100000;
  settings.seed = ctx.seed;
  settings.jobs = ctx.jobs;
  settings.progress = ctx.progress;
  const std::vector<EmpiricalSample> samples = sample_leg_bound(p, settings);

  std::size_t invalid = 0, proof_violations = 0, printed_violations = 0, lemma_violations = 0, zero_bound = 0;
  double max_ratio_proof = 0, max_ratio_printed = 0;
  std::vector<double> ratios_proof, ratios_printed;
  support::CsvTable violations({"variant", "Lx", "Ly", "Lz", "theta", "dLx", "dLy", "dLz", "dL", "dtheta",
                                "displacement", "sphere", "bound"});
  std::vector<std::string> violation_lines;
  for (const EmpiricalSample& e : samples) {
    if (!e.proof.valid) {
      ++invalid;
      continue;
    }
    if (exceeds(e.cylinders, e.spheres)) ++lemma_violations;
    if (e.proof.bound <= 0) {
      ++zero_bound;
      if (e.displacement > 1e-12) ++proof_violations, violation_lines.push_back("proof: " + describe_sample(e));
      continue;
    }
    const double rp = e.displacement / e.proof.bound, rq = e.displacement / e.printed.bound;
    ratios_proof.push_back(rp);
    ratios_printed.push_back(rq);
    max_ratio_proof = std::max(max_ratio_proof, rp);
    max_ratio_printed = std::max(max_ratio_printed, rq);
    auto record = [&](const char* variant, double bound) {
      const Perturbation& s = e.perturbation;
      violations.add_row({std::string(variant), s.from.L.x(), s.from.L.y(), s.from.L.z(), s.from.theta, s.dL.x(),
                          s.dL.y(), s.dL.z(), s.dL.norm(), s.dtheta, e.displacement, static_cast<long long>(e.sphere),
                          bound});
    };
    if (exceeds(e.displacement, e.proof.bound)) {
      ++proof_violations;
      record("proof", e.proof.bound);
      violation_lines.push_back("proof: " + describe_sample(e));
    }
    if (exceeds(e.displacement, e.printed.bound)) {
      ++printed_violations;
      record("printed", e.printed.bound);
    }
  }
  violations.write(ctx.artifact("violations.csv"));

  // Histogram of displacement / bound.
  const int bins = 12;  // [0, 0.1), ..., [1.0, 1.1), >= 1.1
  std::vector<std::string> categories;
  for (int b = 0; b < bins - 1; ++b) {
    char c[32];
    std::snprintf(c, sizeof c, "%.1f-%.1f", b / 10.0, (b + 1) / 10.0);
    categories.push_back(c);
  }
  categories.push_back(">= 1.1");
  auto histogram = [&](const std::vector<double>& ratios) {
    std::vector<double> h(bins, 0);
    for (double r : ratios) h[static_cast<size_t>(std::min(bins - 1, static_cast<int>(r * 10)))] += 1;
    return h;
  };
  support::BarChart chart;
  chart.title = "Theorem 4.3.1: true largest displacement / bound";
  chart.y_label = "samples";
  chart.y_log = true;
  chart.categories = categories;
  chart.groups = {{"proof variant", histogram(ratios_proof)}, {"printed statement", histogram(ratios_printed)}};
  chart.save(ctx.artifact("ratio-histogram.svg"));
  support::CsvTable hist({"bin", "proof", "printed"});
  {
    const auto hp = histogram(ratios_proof), hq = histogram(ratios_printed);
    for (int b = 0; b < bins; ++b) hist.add_row({categories[static_cast<size_t>(b)], hp[static_cast<size_t>(b)], hq[static_cast<size_t>(b)]});
  }
  hist.write(ctx.artifact("ratio-histogram.csv"));

  support::ClaimResult r;
  r.artifacts = {"ratio-histogram.svg", "ratio-histogram.csv", "violations.csv"};
  r.measured = {{"samples", samples.size()},
                {"outside_assumptions", invalid},
                {"proof_violations", proof_violations},
                {"printed_violations", printed_violations},
                {"lemma_4_3_1_violations", lemma_violations},
                {"max_ratio_proof", max_ratio_proof},
                {"max_ratio_printed", max_ratio_printed},
                {"parameters", p.to_json()},
                {"seed", ctx.seed}};
  char line[256];
  std::snprintf(line, sizeof line, "%zu samples: %zu violations of the proof's bound (max ratio %.3f), %zu of the printed statement (max ratio %.3f)",
                samples.size(), proof_violations, max_ratio_proof, printed_violations, max_ratio_printed);
  r.ours = line;
  r.comparisons = {
      {"samples with displacement > bound (proof variant)", "0 (Theorem 4.3.1)", std::to_string(proof_violations)},
      {"samples with displacement > bound (printed statement)", "0 (Theorem 4.3.1)", std::to_string(printed_violations)},
      {"largest displacement / bound (proof variant)", "<= 1", support::format_measured(max_ratio_proof)},
      {"cylinder points beyond the spheres' maximum", "0 (Lemma 4.3.1)", std::to_string(lemma_violations)},
  };
  std::string details =
      "Leg of Fig. 4.8 with the standard parameters of §4.3.5 but lambda_max = 5 pi/6 (the printed pi/3 = "
      "lambda_min admits no motion along L). Configurations: gamma uniform on the cap gamma <= gamma_max, lambda "
      "uniform in [lambda_min, lambda_max], theta uniform; perturbations: ||dL|| log-uniform in [5e-5, 0.05] m and "
      "|dtheta| in [2e-4, 0.2] rad (each zero with probability 1/10), the perturbed configuration also within the "
      "restrictions. Displacement: 256 points per sphere refined by a conditional-gradient ascent, and 288 points on "
      "each cylinder.";
  const std::size_t shown = std::min<std::size_t>(violation_lines.size(), 20);
  for (std::size_t i = 0; i < shown; ++i) details += "\nViolation: " + violation_lines[i];
  if (violation_lines.size() > shown) details += "\n(" + std::to_string(violation_lines.size() - shown) + " more in violations.csv)";
  r.details = details;
  if (invalid > 0)
    r.details += "\n" + std::to_string(invalid) +
                 " samples fall outside the checkable assumptions of the proof (E.7, E.8, F.5, G.11) and were not "
                 "compared: the theorem does not claim anything for them.";
  if (proof_violations == 0 && lemma_violations == 0) {
    r.verdict = support::Verdict::reproduced;
    if (printed_violations > 0)
      r.details += "\nThe printed statement of the theorem (without the beta term of (4.51)) is violated by " +
                   std::to_string(printed_violations) + " samples: only the proof's version is a bound.";
  } else {
    r.verdict = support::Verdict::failed;
    r.reason = std::to_string(proof_violations) + " samples within the proof's assumptions exceed its bound, " +
               std::to_string(lemma_violations) + " contradict Lemma 4.3.1";
  }
  return r;
}

}  // namespace

support::Claim empirical_claim() {
  return {"thm-4.3.1-empirical", "§4.3.3, Theorem 4.3.1, Lemma 4.3.1",
          "Bound on the leg's point displacements, checked on random configurations",
          "No point of the leg moves more than B(||dL||, |dtheta|) from (L, theta) to (L + dL, theta + dtheta)",
          run_empirical};
}

}  // namespace footlab::bounds
