// Claim flea-greedy (§6.1): greedy jump counts beside the lower bound ⌈L*/l_max⌉ (L* the
// shortest weakly collision-free disk path: any jump sequence is such a path, Prop. 6.1.1) and
// beside the optimum of a lattice-restricted flea (breadth-first search, spacing the largest
// power of two <= l_max/8).
#include <algorithm>
#include <cmath>
#include <map>

#include "geometry/claims.hpp"
#include "geometry/draw.hpp"
#include "geometry/flea.hpp"
#include "geometry/random_instances.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"
#include "support/text.hpp"

namespace footlab::geometry {

namespace {
struct FleaRow {
  std::size_t obstacles = 0, vertices = 0;
  double l_max = 0, length = 0, lower_length = 0;
  std::size_t greedy = 0, lower = 0, lattice = 0;
  bool found = false;
  std::string failure;
};
}  // namespace

support::ClaimResult run_flea_greedy(const support::ClaimContext& ctx) {
  const std::size_t count = ctx.quick() ? 50 : 200;
  std::vector<FleaRow> rows(count);
  support::for_each_item(ctx, "flea-greedy", count, [&](std::size_t i) {
    FleaInstance inst = random_flea_instance(support::derive_seed(ctx.seed, i));
    FleaRow& row = rows[i];
    row.obstacles = inst.env.polygons.size();
    for (const auto& p : inst.env.polygons) row.vertices += p.exact.size();
    row.l_max = to_double(inst.l_max);
    FleaPlan plan = plan_flea(inst.env, inst.l_max);
    row.found = plan.found;
    row.failure = check_flea_plan(inst.env, plan);
    if (plan.found) {
      row.greedy = plan.jumps.size() - 1;
      row.length = plan.length;
      row.lower = plan.lower_bound_jumps;
      row.lower_length = plan.lower_bound_length;
      std::vector<Vec2> lattice_path;
      row.lattice = lattice_flea_optimum(inst.env, inst.l_max, 8, &lattice_path);
      if (row.lattice > 0 && row.failure.empty()) {
        if (auto why = check_jumps(inst.env, inst.l_max, lattice_path); !why.empty()) row.failure = "lattice: " + why;
      }
      if (row.failure.empty() && row.greedy < row.lower) row.failure = "greedy below the lower bound";
    }
  });

  support::CsvTable table({"instance", "obstacles", "vertices", "l_max", "disk_path_length", "lower_bound_length",
                           "greedy_jumps", "lower_bound_jumps", "lattice_optimum_jumps", "verified"});
  std::size_t failures = 0, solved = 0, with_lattice = 0, greedy_at_most_lattice = 0, greedy_at_lower = 0;
  std::vector<double> ratios;
  std::map<long long, double> excess;  // greedy - lattice optimum -> instances
  for (std::size_t i = 0; i < count; ++i) {
    const auto& r = rows[i];
    table.add_row({static_cast<long long>(i), static_cast<long long>(r.obstacles), static_cast<long long>(r.vertices),
                   r.l_max, r.length, r.lower_length, static_cast<long long>(r.greedy),
                   static_cast<long long>(r.lower), static_cast<long long>(r.lattice),
                   std::string(r.failure.empty() ? "yes" : r.failure)});
    if (!r.failure.empty()) ++failures;
    if (!r.found) continue;
    ++solved;
    if (r.greedy == r.lower) ++greedy_at_lower;
    if (r.lattice == 0) continue;
    ++with_lattice;
    ratios.push_back(double(r.greedy) / double(r.lattice));
    if (r.greedy <= r.lattice) ++greedy_at_most_lattice;
    excess[static_cast<long long>(r.greedy) - static_cast<long long>(r.lattice)] += 1;
  }
  table.write(ctx.artifact("flea_greedy.csv"));
  std::sort(ratios.begin(), ratios.end());
  auto quantile = [&](double q) { return ratios.empty() ? 0.0 : ratios[std::min(ratios.size() - 1, std::size_t(q * ratios.size()))]; };
  double mean = 0;
  for (double x : ratios) mean += x;
  mean = ratios.empty() ? 0 : mean / ratios.size();

  support::BarChart chart;
  chart.title = "greedy jumps minus lattice-optimal jumps (" + std::to_string(with_lattice) + " instances)";
  chart.y_label = "instances";
  support::BarChart::Group group{"instances", {}};
  for (auto [d, n] : excess) {
    chart.categories.push_back(std::to_string(d));
    group.values.push_back(n);
  }
  chart.groups.push_back(group);
  chart.save(ctx.artifact("flea_greedy_excess.svg"));
  // One plan drawn like Fig. 6.2.
  FleaInstance example = random_flea_instance(support::derive_seed(ctx.seed, 0));
  draw_flea_plan(example.env, plan_flea(example.env, example.l_max), ctx.artifact("flea_plan_example.svg"),
                 "instance 0: shrunk obstacles, shortest disk path, greedy jumps (Fig. 6.2)");

  support::ClaimResult result;
  result.artifacts = {"flea_greedy.csv", "flea_greedy_excess.svg", "flea_plan_example.svg"};
  result.measured = {{"instances", count},        {"solved", solved},
                     {"failures", failures},      {"with_lattice_optimum", with_lattice},
                     {"greedy_over_lattice_mean", mean},
                     {"greedy_over_lattice_median", quantile(0.5)},
                     {"greedy_over_lattice_max", ratios.empty() ? 0.0 : ratios.back()},
                     {"greedy_at_most_lattice", greedy_at_most_lattice},
                     {"greedy_equals_lower_bound", greedy_at_lower}};
  char line[256];
  std::snprintf(line, sizeof line,
                "%zu/%zu solved and verified; greedy/lattice-optimum mean %.3f, median %.3f, max %.3f; "
                "greedy = lower bound on %zu",
                solved - std::min(solved, failures), count, mean, quantile(0.5), ratios.empty() ? 0.0 : ratios.back(),
                greedy_at_lower);
  result.ours = line;
  result.comparisons = {
      {"plans verified (jumps <= l_max, free landings, weakly free disk path)", "all (method is sound)",
       std::to_string(solved - std::min(solved, failures)) + "/" + std::to_string(solved)},
      {"greedy jumps / lattice-optimal jumps (mean)", "close to optimal in practice", support::format_measured(mean)},
      {"greedy jumps / lattice-optimal jumps (max)", "no bound proven (open question)",
       support::format_measured(ratios.empty() ? 0.0 : ratios.back())},
      {"instances where greedy = ⌈L*/l_max⌉ (provably optimal)", "—",
       std::to_string(greedy_at_lower) + "/" + std::to_string(solved)},
  };
  result.details =
      "Each instance: a random field with star-shaped obstacles; the plan is checked exactly (GMP): "
      "each jump no longer than l_max, each landing point strictly outside every obstacle, and the "
      "disk path covered by pieces whose disks all contain a common free point. The lower bound "
      "⌈L*/l_max⌉ holds for every flea (Prop. 6.1.1); the lattice optimum (spacing l_max/8) is an "
      "upper bound on the true optimum, so greedy/lattice can fall below 1. Lattice spacing: the largest power of two <= l_max/8.";
  if (failures > 0) {
    result.verdict = support::Verdict::failed;
    result.reason = std::to_string(failures) + " plan(s) failed their exact check";
  } else if (mean <= 1.2) {
    result.verdict = support::Verdict::reproduced;
  } else {
    result.verdict = support::Verdict::deviates;
    result.reason = "greedy uses on average more than 20% more jumps than the lattice optimum";
  }
  return result;
}

}  // namespace footlab::geometry
