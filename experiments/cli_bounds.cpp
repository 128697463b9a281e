// footlab bounds leg | hausdorff | table: the sensitivity bounds of §4.3 (Theorems 4.3.1 and
// 4.3.2) and the grid covering of Table 4.1.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "bounds/bound_json.hpp"
#include "bounds/covering.hpp"
#include "bounds/hausdorff_bound.hpp"
#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "support/csv.hpp"
#include "support/error.hpp"

namespace footlab::experiments {

namespace {

using bounds::Parameters;
using support::Json;

struct CommonOptions {
  std::vector<std::string> params;
  std::string variant = "proof";
  bool json = false;
};

void add_common(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--param", o.params,
                 "name=value overrides of the §4.3.5 standard values: r_T, r_C, r_F, l, r_max (m), lambda_min, "
                 "lambda_max, gamma_max (rad)");
  cmd.add_option("--variant", o.variant, "Theorem 4.3.1 as its proof computes it (proof), as printed (printed), or "
                                         "the per-sphere bounds as printed (printed-spheres)")
      ->capture_default_str();
  cmd.add_flag("--json", o.json, "Print JSON");
}

void print_leg_text(const bounds::LegBound& b) {
  if (!b.valid) {
    std::cout << "no bound: assumption " << bounds::to_string(b.failed) << " fails: " << bounds::describe(b.failed) << "\n";
    return;
  }
  std::printf("bound: %.9g m (largest term %s)\n", b.bound, b.terms[static_cast<size_t>(b.largest)].equation);
  for (int i = 0; i < b.term_count; ++i) {
    const auto& t = b.terms[static_cast<size_t>(i)];
    std::printf("  %-16s %-50s %.9g m\n", t.equation, t.name, t.value);
  }
}

struct LegOptions : CommonOptions {
  double dL = 0, dtheta = 0;
};

void run_leg(const LegOptions& o) {
  bounds::require_finite(o.dL, "--dL", true);
  bounds::require_finite(o.dtheta, "--dtheta", false);
  const Parameters p = bounds::parse_parameters(o.params, "--param");
  const bounds::Variant v = bounds::parse_variant(o.variant, "--variant");
  const bounds::LegBound b = bounds::leg_bound(p, v, o.dL, o.dtheta);
  if (!o.json) return print_leg_text(b);
  print_json(bounds::leg_answer_json(b, p, v, o.dL, o.dtheta));
}

struct HausdorffOptions : CommonOptions {
  double dx = 0, dy = 0, dtheta = 0;
};

void run_hausdorff(const HausdorffOptions& o) {
  bounds::require_finite(o.dx, "--dx", false);
  bounds::require_finite(o.dy, "--dy", false);
  bounds::require_finite(o.dtheta, "--dtheta", false);
  const Parameters p = bounds::parse_parameters(o.params, "--param");
  const bounds::Variant v = bounds::parse_variant(o.variant, "--variant");
  const bounds::HausdorffBound h = bounds::hausdorff_bound(bounds::LegBoundModel(p, v), o.dx, o.dy, o.dtheta);
  if (!o.json) {
    if (!h.valid()) return print_leg_text(h.leg);
    std::printf("bound: %.9g m = CoM shift %.6g + Omega %.6g + B(%.6g m, %.6g rad) %.6g\n", h.bound, h.com_shift,
                h.omega, h.leg_dL, h.leg_dtheta, h.leg.bound);
    return;
  }
  print_json(bounds::hausdorff_answer_json(h, p, v, o.dx, o.dy, o.dtheta));
}

struct TableOptions : CommonOptions {
  std::vector<std::string> points, margins;
  std::string convention = "half";
  double max_points = 1e9;
};

std::vector<std::int64_t> parse_counts(const std::vector<std::string>& items, const std::string& flag) {
  std::vector<std::int64_t> out;
  for (const auto& item : items)
    for (double v : parse_number_list(item, flag)) {
      if (!(v >= 1 && v <= 1e12 && std::floor(v) == v))
        throw InputError(flag, "'" + item + "': a number of points is an integer between 1 and 10^12");
      out.push_back(static_cast<std::int64_t>(v));
    }
  return out;
}

Json shape_json(const bounds::CoveringResult& c) {
  if (!c.found) return {{"valid", false}, {"margin", nullptr}};
  return {{"valid", true},
          {"margin", c.margin},
          {"shape", {c.shape.nx, c.shape.ny, c.shape.ntheta}},
          {"grid_points", c.shape.points()},
          {"shapes_evaluated", c.shapes_evaluated}};
}

void run_table(const TableOptions& o) {
  const Parameters p = bounds::parse_parameters(o.params, "--param");
  const bounds::Variant v = bounds::parse_variant(o.variant, "--variant");
  const bounds::Convention c = bounds::parse_convention(o.convention, "--convention");
  std::vector<std::int64_t> points = parse_counts(o.points, "--points");
  std::vector<double> margins;
  for (const auto& m : o.margins)
    for (double x : parse_number_list(m, "--margins")) {
      if (!(x > 0 && std::isfinite(x))) throw InputError("--margins", "a margin is a positive number of metres");
      margins.push_back(x);
    }
  if (!(o.max_points >= 1 && o.max_points <= 1e12 && std::floor(o.max_points) == o.max_points))
    throw InputError("--max-points", "an integer between 1 and 10^12");
  if (points.empty() && margins.empty()) points = {1000, 10000, 100000, 1000000, 10000000, 100000000};
  const bounds::CoveringProblem problem(p, v, c);

  Json rows = Json::array(), margin_rows = Json::array();
  for (std::int64_t n : points) {
    Json row = shape_json(bounds::best_covering(problem, n));
    row["points"] = n;
    rows.push_back(row);
  }
  for (double m : margins) {
    const bounds::MarginResult r = bounds::fewest_points(problem, m, static_cast<std::int64_t>(o.max_points));
    Json row = r.found ? shape_json(r.covering) : Json{{"valid", false}};
    row["margin_asked"] = m;
    row["points"] = r.found ? Json(r.points) : Json(nullptr);
    margin_rows.push_back(row);
  }
  if (o.json) {
    print_json({{"rows", rows}, {"margins", margin_rows}, {"convention", bounds::to_string(c)},
                {"variant", bounds::to_string(v)}, {"parameters", p.to_json()}});
    return;
  }
  if (!rows.empty()) std::printf("%14s  %-22s  %s\n", "points", "grid nx x ny x ntheta", "margin");
  for (const Json& r : rows) {
    if (!r["valid"].get<bool>()) {
      std::printf("%14lld  no shape satisfies the proof's assumptions\n", r["points"].get<long long>());
      continue;
    }
    char shape[64];
    std::snprintf(shape, sizeof shape, "%lld x %lld x %lld", r["shape"][0].get<long long>(),
                  r["shape"][1].get<long long>(), r["shape"][2].get<long long>());
    std::printf("%14lld  %-22s  %.1f cm\n", r["points"].get<long long>(), shape, 100 * r["margin"].get<double>());
  }
  for (const Json& r : margin_rows) {
    if (r["points"].is_null())
      std::printf("margin %.1f cm: not reached with %.0f points\n", 100 * r["margin_asked"].get<double>(), o.max_points);
    else
      std::printf("margin %.1f cm: %lld points (%lld x %lld x %lld, margin %.2f cm)\n",
                  100 * r["margin_asked"].get<double>(), r["points"].get<long long>(), r["shape"][0].get<long long>(),
                  r["shape"][1].get<long long>(), r["shape"][2].get<long long>(), 100 * r["margin"].get<double>());
  }
}

}  // namespace

void add_bounds_commands(CLI::App& root) {
  CLI::App* cmd = root.add_subcommand("bounds", "Sensitivity bounds of §4.3: Theorems 4.3.1, 4.3.2 and Table 4.1");
  cmd->require_subcommand(1);

  auto l = std::make_shared<LegOptions>();
  CLI::App* leg = cmd->add_subcommand("leg", "Theorem 4.3.1: bound on the displacement of the leg's points");
  leg->add_option("--dL", l->dL, "||dL||: change of the hip-ankle vector (m)")->required();
  leg->add_option("--dtheta", l->dtheta, "dtheta: change of the foot's yaw (rad)")->required();
  add_common(*leg, *l);
  leg->callback([l] { run_leg(*l); });

  auto h = std::make_shared<HausdorffOptions>();
  CLI::App* haus = cmd->add_subcommand("hausdorff", "Theorem 4.3.2: bound on the Hausdorff distance of swept volumes");
  haus->add_option("--dx", h->dx, "change of SF_x(0) (m)")->required();
  haus->add_option("--dy", h->dy, "change of SF_y(0) (m)")->required();
  haus->add_option("--dtheta", h->dtheta, "change of SF_theta(0) (rad)")->required();
  add_common(*haus, *h);
  haus->callback([h] { run_hausdorff(*h); });

  auto t = std::make_shared<TableOptions>();
  CLI::App* table = cmd->add_subcommand("table", "Table 4.1: best regular grid covering of the input space");
  table->add_option("--points", t->points, "Numbers of points (default: the rows of Table 4.1)");
  table->add_option("--margins", t->margins, "Margins (m): the fewest points reaching each");
  table->add_option("--convention", t->convention, "Nearest-neighbour offset: half or full spacing (range / cells)")
      ->capture_default_str();
  table->add_option("--max-points", t->max_points, "Largest number of points tried for --margins")->capture_default_str();
  add_common(*table, *t);
  table->callback([t] { run_table(*t); });
}

}  // namespace footlab::experiments
