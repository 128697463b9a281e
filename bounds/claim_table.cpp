// Claim table-4.1 (§4.3.5, Table 4.1): the number of grid points needed to cover the input
// space for a margin, recomputed under every reading of the printed lambda_max.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bounds/claims.hpp"
#include "bounds/table_readings.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"

namespace footlab::bounds {

namespace {

constexpr double kTolerance = 0.05;  // "reproduced": every row within 5% of the printed margin

std::vector<double> lambda_max_grid(bool quick) {
  // The printed value, round fractions of pi, and a finer grid towards the straight knee.
  std::vector<double> f = {1.0 / 3, 2.0 / 3, 5.0 / 6, 0.9, 0.95, 0.96, 0.97, 0.98, 0.99};
  if (!quick)
    for (int k = 34; k <= 99; ++k) f.push_back(k / 100.0);
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end(), [](double a, double b) { return std::fabs(a - b) < 1e-9; }), f.end());
  std::vector<double> values;
  for (double x : f) values.push_back(x * kPi);
  return values;
}

std::string cm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f cm", 100 * metres);
  return buf;
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100 * x);
  return buf;
}

support::ClaimResult run_table(const support::ClaimContext& ctx) {
  const Parameters base;  // §4.3.5 standard values; only lambda_max is read differently
  // printed-spheres differs from proof only when r_T != r_C or the foot term is the largest, not
  // with the standard values: it is tried at full scale only.
  const std::vector<Variant> variants = ctx.quick() ? std::vector<Variant>{Variant::proof, Variant::printed}
                                                    : std::vector<Variant>{Variant::proof, Variant::printed, Variant::printed_spheres};
  const std::vector<Reading> readings = table_readings(base, lambda_max_grid(ctx.quick()), variants, ctx.jobs, ctx.progress);
  const auto& thesis = table_4_1();

  support::CsvTable csv({"lambda_max", "lambda_max_over_pi", "convention", "variant", "points", "nx", "ny", "ntheta",
                         "grid_points", "margin_cm", "thesis_cm", "relative_deviation"});
  for (const Reading& r : readings)
    for (size_t i = 0; i < thesis.size(); ++i) {
      const CoveringResult& c = r.rows[i];
      csv.add_row({r.lambda_max, r.lambda_max / kPi, to_string(r.convention), to_string(r.variant),
                   static_cast<long long>(thesis[i].points), static_cast<long long>(c.shape.nx),
                   static_cast<long long>(c.shape.ny), static_cast<long long>(c.shape.ntheta),
                   static_cast<long long>(c.shape.points()), c.found ? 100 * c.margin : NAN, thesis[i].margin_cm,
                   c.found ? (100 * c.margin - thesis[i].margin_cm) / thesis[i].margin_cm : NAN});
    }
  csv.write(ctx.artifact("readings.csv"));

  const Reading* best = &readings.front();
  for (const Reading& r : readings)
    if (r.max_relative_deviation < best->max_relative_deviation) best = &r;
  const Reading* printed_reading = nullptr;  // the parameters exactly as printed, proof variant, best convention
  for (const Reading& r : readings)
    if (std::fabs(r.lambda_max - base.lambda_max) < 1e-12 && r.variant == Variant::proof &&
        r.convention == best->convention)
      printed_reading = &r;

  // Figure 1: every lambda_max reading for the best convention and variant, thesis overlaid.
  std::vector<double> thesis_x, thesis_y;
  for (const auto& row : thesis) thesis_x.push_back(static_cast<double>(row.points)), thesis_y.push_back(row.margin_cm);
  auto series_of = [&](const Reading& r) {
    std::vector<double> x, y;
    for (size_t i = 0; i < thesis.size(); ++i)
      if (r.rows[i].found) x.push_back(static_cast<double>(thesis[i].points)), y.push_back(100 * r.rows[i].margin);
    return std::make_pair(x, y);
  };
  {
    support::LinePlot plot;
    plot.title = "Table 4.1: margin vs points, " + to_string(best->convention) + " offsets, " + to_string(best->variant) +
                 " variant, for each lambda_max reading";
    plot.x_label = "grid points";
    plot.y_label = "margin (cm)";
    plot.x_log = plot.y_log = true;
    for (const Reading& r : readings) {
      if (r.convention != best->convention || r.variant != best->variant) continue;
      auto [x, y] = series_of(r);
      char name[64];
      std::snprintf(name, sizeof name, "%.3g pi", r.lambda_max / kPi);
      plot.add(name, x, y, support::Series::Style::line).dashed = &r != best;
    }
    plot.add("thesis Table 4.1", thesis_x, thesis_y, support::Series::Style::points).color = support::Color{0, 0, 0, 1};
    plot.save(ctx.artifact("margin-vs-points-readings.svg"));
  }
  // Figure 2: the best lambda_max of each convention x variant, thesis overlaid.
  {
    support::LinePlot plot;
    plot.title = "Table 4.1: the closest lambda_max reading of each convention and variant";
    plot.x_label = "grid points";
    plot.y_label = "margin (cm)";
    plot.x_log = plot.y_log = true;
    for (Convention c : {Convention::half, Convention::full})
      for (Variant v : variants) {
        const Reading* b = nullptr;
        for (const Reading& r : readings)
          if (r.convention == c && r.variant == v && (!b || r.max_relative_deviation < b->max_relative_deviation)) b = &r;
        auto [x, y] = series_of(*b);
        plot.add(b->label() + " (max dev " + percent(b->max_relative_deviation) + ")", x, y, support::Series::Style::line);
      }
    plot.add("thesis Table 4.1", thesis_x, thesis_y, support::Series::Style::points).color = support::Color{0, 0, 0, 1};
    plot.save(ctx.artifact("margin-vs-points-best.svg"));
  }

  support::ClaimResult result;
  result.artifacts = {"margin-vs-points-best.svg", "margin-vs-points-readings.svg", "readings.csv"};
  for (size_t i = 0; i < thesis.size(); ++i) {
    const CoveringResult& c = best->rows[i];
    char q[96], shape[96];
    std::snprintf(q, sizeof q, "margin with %lld points", static_cast<long long>(thesis[i].points));
    std::snprintf(shape, sizeof shape, " (%lld x %lld x %lld)", static_cast<long long>(c.shape.nx),
                  static_cast<long long>(c.shape.ny), static_cast<long long>(c.shape.ntheta));
    char th[32];
    std::snprintf(th, sizeof th, "%.1f cm", thesis[i].margin_cm);
    result.comparisons.push_back({q, th, (c.found ? cm(c.margin) + shape : "no valid shape")});
  }
  // "for a margin of 10cm, about 1,000,000 points are needed" (§4.3.5), under the best reading.
  {
    Parameters p = base;
    p.lambda_max = best->lambda_max;
    const MarginResult m = fewest_points(CoveringProblem(p, best->variant, best->convention), 0.10, 1000000000);
    result.comparisons.push_back({"points for a 10 cm margin", "about 1,000,000",
                                  m.found ? std::to_string(m.points) : "more than 10^9"});
    result.measured["points_for_10cm"] = m.found ? support::Json(m.points) : support::Json(nullptr);
  }
  if (printed_reading)
    result.comparisons.push_back({"max relative deviation, parameters as printed (lambda_max = pi/3, proof, " +
                                      to_string(printed_reading->convention) + ")",
                                  "0%", percent(printed_reading->max_relative_deviation)});

  result.measured["best_reading"] = {{"lambda_max", best->lambda_max},
                                     {"lambda_max_over_pi", best->lambda_max / kPi},
                                     {"convention", to_string(best->convention)},
                                     {"variant", to_string(best->variant)},
                                     {"max_relative_deviation", best->max_relative_deviation}};
  support::Json rows = support::Json::array();
  for (size_t i = 0; i < thesis.size(); ++i)
    rows.push_back({{"points", thesis[i].points}, {"thesis_cm", thesis[i].margin_cm},
                    {"ours_cm", best->rows[i].found ? 100 * best->rows[i].margin : -1},
                    {"shape", {best->rows[i].shape.nx, best->rows[i].shape.ny, best->rows[i].shape.ntheta}}});
  result.measured["best_rows"] = rows;
  result.measured["readings_tried"] = readings.size();
  result.measured["tolerance"] = kTolerance;

  result.ours = "closest reading " + best->label() + ": max deviation " + percent(best->max_relative_deviation);
  char details[1024];
  std::snprintf(details, sizeof details,
                "The printed parameters give lambda_max = pi/3 = lambda_min. We recomputed Table 4.1 for %zu "
                "readings: %zu values of lambda_max x 2 covering conventions (offset = half or full spacing, "
                "spacing = range / cells) x %zu variants of Theorem 4.3.1, everything else as printed. For each "
                "budget the best regular grid shape is found by an exact search. The closest reading is %s, "
                "whose largest relative deviation over the six rows is %s (tolerance %s).",
                readings.size(), readings.size() / (2 * variants.size()), variants.size(), best->label().c_str(),
                percent(best->max_relative_deviation).c_str(), percent(kTolerance).c_str());
  result.details = details;
  if (best->max_relative_deviation <= kTolerance) {
    result.verdict = support::Verdict::reproduced;
  } else {
    result.verdict = support::Verdict::deviates;
    result.reason = "no lambda_max reading, covering convention or variant comes within " + percent(kTolerance) +
                    " of every row; the closest (" + best->label() + ") deviates by up to " +
                    percent(best->max_relative_deviation);
  }
  return result;
}

}  // namespace

support::Claim table_claim() {
  return {"table-4.1", "§4.3.5, Table 4.1", "Grid covering of the input space by Theorem 4.3.2",
          "1,000 points -> 54.1 cm, 10,000 -> 29.3 cm, 100,000 -> 16.5 cm, 1,000,000 -> 9.4 cm, "
          "10,000,000 -> 5.4 cm, 100,000,000 -> 3.0 cm (standard parameters, lambda_max printed as pi/3)",
          run_table};
}

std::vector<support::Claim> claims() { return {table_claim(), empirical_claim(), tightness_claim()}; }

}  // namespace footlab::bounds
