#include "automata/claims.hpp"

#include <algorithm>
#include <map>

#include "automata/random_machine.hpp"
#include "automata/reach.hpp"
#include "support/cpu_time.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/median.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/text.hpp"
#include "support/timing.hpp"

namespace footlab::automata {

namespace {

using support::median;

struct ScalingRow {
  std::size_t states = 0;
  bool want_reachable = false, reachable = false;
  std::string method;
  double seconds = 0;
};

// A random strongly connected machine with |T| = 4|Q|, weights up to 2^64; even instances ask
// for a random-walk end (reachable), odd ones for a target the hidden modular invariant rules
// out (unreachable).
ScalingRow scaling_instance(std::size_t states, std::uint64_t seed, bool reachable) {
  support::Rng rng(seed);
  RandomMachineSpec spec{states, 4 * states, BigInt(1) << 64, reachable ? 0u : 2 + rng.below(97)};
  const RandomMachine rm = random_machine(spec, rng);
  const Configuration source{0, 0, 0};
  Configuration target = random_walk_end(rm.machine, source, 5 * states, rng);
  if (!reachable) target = unreachable_target(rm, source, target, rng);
  ReachQuery q{&rm.machine, source, target};
  const double t0 = support::thread_cpu_seconds();  // the instances run side by side: each its thread's time
  const ReachResult r = reach(q);
  return ScalingRow{states, reachable, r.reachable, r.stats.method, support::thread_cpu_seconds() - t0};
}

struct FarRow {
  BigInt distance;
  bool agree = false, bfs_reachable = false;
  double smt_seconds = 0, bfs_seconds = 0;
  std::uint64_t configurations = 0;
};

// Small weights on the lattice 100 Z^2 so that bfs is exact in a box around a target at
// least 10^4 away (reached by a drifting walk).
FarRow far_instance(std::uint64_t seed, std::size_t states) {
  support::Rng rng(seed);
  RandomMachine rm = random_machine(RandomMachineSpec{states, 4 * states, 3, 0}, rng);
  Machine scaled;
  for (StateId q = 0; q < rm.machine.state_count(); ++q) scaled.add_state(rm.machine.state_name(q));
  for (const Transition& t : rm.machine.transitions()) scaled.add_transition(t.from, 100 * t.dx, 100 * t.dy, t.to);
  const Configuration source{0, 0, 0};
  const Configuration target = drifting_walk_end(scaled, source, 10000, rng);
  FarRow row;
  row.distance = abs(target.x) > abs(target.y) ? BigInt(abs(target.x)) : BigInt(abs(target.y));
  // smt and bfs one after the other on the same thread, in thread CPU time: each far instance is
  // a round of the two (support/timing.hpp), so a slow spell of the machine falls on both.
  ReachQuery q{&scaled, source, target};
  ReachQuery box = q;
  box.engine = Engine::bfs;
  box.box = support::to_int64(row.distance) + 1000;
  ReachResult smt, bfs;
  const std::vector<double> seconds =
      support::interleaved_cpu_seconds(1, {[&] { smt = reach(q); }, [&] { bfs = reach(box); }});
  row.agree = smt.reachable == bfs.reachable;
  row.bfs_reachable = bfs.reachable;
  row.smt_seconds = seconds[0];
  row.bfs_seconds = seconds[1];
  row.configurations = bfs.stats.configurations;
  return row;
}

support::ClaimResult run_reach_scaling(const support::ClaimContext& ctx) {
  const std::vector<std::size_t> sizes = ctx.quick() ? std::vector<std::size_t>{10, 30, 100, 200, 500, 1000}
                                                     : std::vector<std::size_t>{10, 20, 50, 100, 200, 500, 1000};
  const std::size_t per_size = ctx.quick() ? 6 : 20;  // half reachable, half unreachable
  const std::size_t far = ctx.quick() ? 1 : 10;
  const std::size_t far_states = ctx.quick() ? 10 : 20;
  const std::size_t n = sizes.size() * per_size;
  std::vector<ScalingRow> rows(n);
  std::vector<FarRow> far_rows(far);
  support::Progress progress("reach-scaling", n + far, ctx.progress);
  support::parallel_for(n + far, ctx.jobs, [&](std::size_t i) {
    if (i < n) rows[i] = scaling_instance(sizes[i / per_size], support::derive_seed(ctx.seed, i), i % 2 == 0);
    else far_rows[i - n] = far_instance(support::derive_seed(ctx.seed, 1'000'000 + i), far_states);
    progress.advance();
  });
  progress.finish();

  support::CsvTable table({"states", "transitions", "expected", "answer", "method", "seconds"});
  std::map<std::size_t, std::vector<double>> times_reach, times_unreach;
  std::size_t correct = 0;
  for (const ScalingRow& r : rows) {
    const bool ok = r.reachable == r.want_reachable;
    correct += ok;
    (r.want_reachable ? times_reach : times_unreach)[r.states].push_back(r.seconds);
    table.add_row({static_cast<long long>(r.states), static_cast<long long>(4 * r.states),
                   r.want_reachable ? "reachable" : "unreachable",
                   r.reachable ? "reachable" : "unreachable", r.method, r.seconds});
  }
  table.write(ctx.artifact("reach-scaling.csv"));
  support::CsvTable far_table({"distance", "agree", "bfs_reachable", "smt_seconds", "bfs_seconds", "bfs_configurations", "ratio"});
  std::vector<double> ratios;
  std::size_t far_agree = 0;
  for (const FarRow& r : far_rows) {
    far_agree += r.agree;
    const double ratio = r.bfs_seconds / std::max(r.smt_seconds, 1e-9);
    if (r.agree && r.bfs_reachable) ratios.push_back(ratio);
    far_table.add_row({r.distance.get_str(), r.agree ? "yes" : "no", r.bfs_reachable ? "yes" : "no", r.smt_seconds,
                       r.bfs_seconds, static_cast<long long>(r.configurations), ratio});
  }
  far_table.write(ctx.artifact("reach-scaling-vs-bfs.csv"));

  support::LinePlot plot;
  plot.title = "Engine smt on random strongly connected machines (|T| = 4|Q|, weights up to 2^64)";
  plot.x_label = "|Q|";
  plot.y_label = "median seconds";
  plot.x_log = plot.y_log = true;
  std::vector<double> xs, yr, yu, all;
  for (std::size_t s : sizes) {
    xs.push_back(static_cast<double>(s));
    yr.push_back(std::max(median(times_reach[s]), 1e-6));
    yu.push_back(std::max(median(times_unreach[s]), 1e-6));
  }
  plot.add("reachable targets", xs, yr);
  plot.add("unreachable targets", xs, yu);
  plot.save(ctx.artifact("reach-scaling.svg"));

  std::vector<double> t200 = times_reach[200];
  t200.insert(t200.end(), times_unreach[200].begin(), times_unreach[200].end());
  const double median200 = median(t200);
  const double median_ratio = median(ratios);
  support::ClaimResult res;
  res.artifacts = {"reach-scaling.svg", "reach-scaling.csv", "reach-scaling-vs-bfs.csv"};
  res.ours = "median " + support::format_measured(median200) + " s at |Q| = 200; " + std::to_string(correct) + "/" +
             std::to_string(n) + " answers as constructed; smt " + support::format_measured(median_ratio) +
             "x faster than bfs at distance >= 10^4";
  res.comparisons = {
      {"median time of engine smt at |Q| = 200", "< 1 s (our target; the thesis has no timing)",
       support::format_measured(median200) + " s"},
      {"answers equal to the construction", "all", std::to_string(correct) + "/" + std::to_string(n)},
      {"bfs / smt time, targets >= 10^4 away", ">= 100x (our target)", support::format_measured(median_ratio) + "x"},
      {"smt and bfs agree (far targets)", "all", std::to_string(far_agree) + "/" + std::to_string(far)},
  };
  res.measured = {{"median_seconds_q200", median200}, {"correct", correct}, {"instances", n},
                  {"bfs_over_smt_median", median_ratio}, {"far_agree", far_agree}, {"far_instances", far}};
  res.details =
      "Reachability is NP-complete (Thm 2.2.1), but walking-like machines are easy: engine smt decides source and "
      "target in one strongly connected component whose closed walks positively span the plane by a lattice "
      "membership test (witness replayed or modular certificate checked), and everything else with the Z3 "
      "Parikh encoding. Unreachable targets are built from a hidden invariant x - r_q mod m. The bfs comparison "
      "uses 10-state (quick) or 20-state (full) machines, |T| = 4|Q|, with weights in 100 * [-3, 3]^2 and a target at least 10^4 away, with the box "
      "half-width set to the target's distance + 1000.";
  const bool ok = correct == n && far_agree == far;
  if (!ok) {
    res.verdict = support::Verdict::failed;
    res.reason = "answers differ from the construction or from bfs";
  } else if (median200 >= 1 || median_ratio < 100) {
    res.verdict = support::Verdict::deviates;
    res.reason = "a speed target is missed (see the comparison rows)";
  } else {
    res.verdict = support::Verdict::reproduced;
  }
  return res;
}

}  // namespace

std::vector<support::Claim> claims() {
  return {support::Claim{"reach-scaling", "§2.2, Def. 2.2.1", "Reachability at scale",
                         "Reachability in 2-counter machines is decidable (NP-complete); our targets: |Q| = "
                         "200 in < 1 s median, >= 100x faster than breadth-first search on far targets",
                         run_reach_scaling}};
}

}  // namespace footlab::automata
