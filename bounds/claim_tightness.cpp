// Claim bound-tightness: how far Theorem 4.3.1 is from the worst displacement of the leg,
// found with Ipopt from the best random samples.
#include <cmath>
#include <cstdio>

#include "bounds/claims.hpp"
#include "bounds/tightness.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/progress.hpp"

namespace footlab::bounds {

Parameters empirical_parameters();  // claim_empirical.cpp

namespace {

support::ClaimResult run_tightness(const support::ClaimContext& ctx) {
  const Parameters p = empirical_parameters();
  const std::vector<double> dLs = ctx.quick() ? std::vector<double>{0.001, 0.003, 0.01, 0.03, 0.1}
                                              : std::vector<double>{0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1};
  const std::vector<double> dthetas = {0.0, 0.02, 0.1};
  support::CsvTable csv({"dL", "dtheta", "worst_found", "best_sampled", "sphere", "bound_proof", "bound_printed",
                         "ratio_proof", "ratio_printed", "ipopt_runs", "ipopt_converged", "ipopt_rejected"});
  support::LinePlot plot;
  plot.title = "Theorem 4.3.1: bound / worst displacement found (Ipopt)";
  plot.x_label = "||dL|| (m)";
  plot.y_label = "bound / worst case found";
  plot.x_log = true;
  plot.y_log = true;
  std::size_t violations = 0, printed_violations = 0, cells = 0;
  double min_ratio = INFINITY, max_ratio = 0;
  support::Json rows = support::Json::array();
  support::Progress bar("bound-tightness", dLs.size() * dthetas.size(), ctx.progress);
  std::string violation_text;
  for (std::size_t j = 0; j < dthetas.size(); ++j) {
    std::vector<double> x, y, y_printed;
    for (std::size_t i = 0; i < dLs.size(); ++i) {
      TightnessQuery q;
      q.dL = dLs[i];
      q.dtheta = dthetas[j];
      q.random_samples = ctx.quick() ? 300 : 4000;
      q.starts = ctx.quick() ? 3 : 12;
      q.seed = support::derive_seed(ctx.seed, j * 1000 + i);
      q.jobs = ctx.jobs;
      const TightnessResult t = maximise_displacement(p, q);
      ++cells;
      const double ratio = t.proof.bound / t.worst_found, ratio_printed = t.printed.bound / t.worst_found;
      if (t.worst_found > t.proof.bound * (1 + 1e-9)) {
        ++violations;
        char buf[256];
        std::snprintf(buf, sizeof buf, "\nViolation at |dL| = %g, |dtheta| = %g: L = (%.6f, %.6f, %.6f), theta = %.6f, dL = (%.4g, %.4g, %.4g), dtheta = %.4g, displacement %.6g > bound %.6g",
                      t.dL, t.dtheta, t.at.from.L.x(), t.at.from.L.y(), t.at.from.L.z(), t.at.from.theta, t.at.dL.x(), t.at.dL.y(), t.at.dL.z(), t.at.dtheta, t.worst_found, t.proof.bound);
        violation_text += buf;
      }
      if (t.worst_found > t.printed.bound * (1 + 1e-9)) ++printed_violations;
      min_ratio = std::min(min_ratio, ratio);
      max_ratio = std::max(max_ratio, ratio);
      csv.add_row({t.dL, t.dtheta, t.worst_found, t.best_sampled, static_cast<long long>(t.sphere), t.proof.bound,
                   t.printed.bound, ratio, ratio_printed, static_cast<long long>(t.ipopt_runs),
                   static_cast<long long>(t.ipopt_converged), static_cast<long long>(t.ipopt_rejected)});
      rows.push_back({{"dL", t.dL}, {"dtheta", t.dtheta}, {"worst_found", t.worst_found}, {"bound_proof", t.proof.bound},
                      {"bound_printed", t.printed.bound}, {"ratio_proof", ratio}});
      x.push_back(t.dL);
      y.push_back(ratio);
      y_printed.push_back(ratio_printed);
      bar.advance();
    }
    char name[64];
    std::snprintf(name, sizeof name, "|dtheta| = %g, proof", dthetas[j]);
    plot.add(name, x, y).color = support::palette(j);
    std::snprintf(name, sizeof name, "|dtheta| = %g, printed", dthetas[j]);
    auto& s = plot.add(name, x, y_printed);
    s.color = support::palette(j);
    s.dashed = true;
  }
  bar.finish();
  plot.add("ratio 1 (tight)", {dLs.front(), dLs.back()}, {1.0, 1.0}, support::Series::Style::line).color =
      support::Color{0, 0, 0, 0.6};
  plot.save(ctx.artifact("tightness.svg"));
  csv.write(ctx.artifact("tightness.csv"));

  support::ClaimResult r;
  r.artifacts = {"tightness.svg", "tightness.csv"};
  r.measured = {{"rows", rows}, {"violations_proof", violations}, {"violations_printed", printed_violations},
                {"min_ratio", min_ratio}, {"max_ratio", max_ratio}, {"seed", ctx.seed}, {"parameters", p.to_json()}};
  char line[256];
  std::snprintf(line, sizeof line, "bound / worst case found between %.2f and %.2f over %zu (||dL||, |dtheta|) pairs", min_ratio,
                max_ratio, cells);
  r.ours = line;
  r.comparisons = {{"bound / worst displacement found", "not stated (the bound is called impractical, §4.3.5)", line},
                   {"pairs where the worst case exceeds the proof's bound", "0", std::to_string(violations)},
                   {"pairs where it exceeds the printed statement", "0", std::to_string(printed_violations)}};
  r.details = "Ipopt (limited-memory Hessian, finite-difference gradients) maximises the displacement of a point of "
              "one sphere over the configuration (gamma, azimuth, lambda, theta), the direction of dL and the point, "
              "with both configurations within the restrictions, from the best random candidates; the optimiser's "
              "answer is re-evaluated over all points of the leg. Parameters as in thm-4.3.1-empirical." +
              violation_text;
  if (violations == 0) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::failed;
    r.reason = std::to_string(violations) + " (||dL||, |dtheta|) pairs with a displacement above the proof's bound";
  }
  return r;
}

}  // namespace

support::Claim tightness_claim() {
  return {"bound-tightness", "§4.3.3, Theorem 4.3.1; §4.3.5",
          "How far Theorem 4.3.1 is from tight",
          "Theorem 4.3.1 bounds the displacement; the thesis gives no tightness estimate and calls the resulting "
          "covering impractical",
          run_tightness};
}

}  // namespace footlab::bounds
