// Claims thm-2.2.2 (the algorithm of App. A agrees with the 9 reachability queries of §2.2 plus
// a graph search) and app-a-linear (its running time is linear in the machine's size).
#include <algorithm>
#include <cmath>
#include <map>

#include "automata/baselines.hpp"
#include "automata/claims_ii.hpp"
#include "automata/reach.hpp"
#include "automata/universal.hpp"
#include "automata/uturn_random.hpp"
#include "automata/witness_check.hpp"
#include "support/cpu_time.hpp"
#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/figure.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"
#include "support/text.hpp"

namespace footlab::automata {

namespace {
// The timing of app-a-linear is in thread CPU time: it does not count the time other processes of
// a loaded machine take from us.
using support::thread_cpu_seconds;

// §2.2: universal from q0 iff every state is reachable from q0 (graph search) and
// (q0, u, v) is reachable from (q0, 0, 0) for the 9 vectors (u, v) in {-1, 0, 1}^2.
bool universal_by_queries(const Machine& m, StateId q0, std::uint64_t& queries) {
  std::vector<char> seen(m.state_count(), 0);
  std::vector<StateId> queue{q0};
  seen[q0] = 1;
  const auto out = m.outgoing();
  for (std::size_t h = 0; h < queue.size(); ++h)
    for (TransitionId t : out[queue[h]])
      if (!seen[m.transition(t).to]) seen[m.transition(t).to] = 1, queue.push_back(m.transition(t).to);
  if (queue.size() != m.state_count()) return false;
  for (int u = -1; u <= 1; ++u)
    for (int v = -1; v <= 1; ++v) {
      ++queries;
      ReachQuery q{&m, Configuration{q0, 0, 0}, Configuration{q0, u, v}};
      if (!reach(q).reachable) return false;
    }
  return true;
}

struct Row {
  std::size_t states = 0, transitions = 0;
  Obstruction obstruction = Obstruction::none;
  bool ours = false, reference = false, involution_found = false;
  UniversalStep step = UniversalStep::none;
  double ours_seconds = 0, reference_seconds = 0;
  std::uint64_t queries = 0;
  int witnesses = 0, witnesses_replayed = 0;
  std::string error;
};
// A row travels between the ranks of `footlab reproduce` under mpirun (support::map_items).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Row, states, transitions, obstruction, ours, reference, involution_found, step,
                                   ours_seconds, reference_seconds, queries, witnesses, witnesses_replayed, error)

Row run_one(std::uint64_t seed) {
  const UniversalTrial trial = universal_trial(seed);
  const RandomUturnMachine& rm = trial.random;
  const Machine& m = rm.machine;
  Row row;
  row.states = m.state_count();
  row.transitions = m.transition_count();
  row.obstruction = rm.obstruction;
  ensure(check_involution(m, rm.involution).ok, "thm-2.2.2: the generator broke conditions 1-2");
  row.involution_found = search_involution(m).involution.has_value();
  double t0 = thread_cpu_seconds();  // the machines run side by side: each its thread's time
  const UniversalResult r = decide_universal(m, 0);
  row.ours_seconds = thread_cpu_seconds() - t0;
  row.ours = r.universal;
  row.step = r.failed_step;
  t0 = thread_cpu_seconds();
  row.reference = universal_by_queries(m, 0, row.queries);
  row.reference_seconds = thread_cpu_seconds() - t0;
  if (r.universal) {
    UturnPaths uturn(m, rm.involution);
    for (const Configuration& target : trial.targets) {
      ++row.witnesses;
      try {
        const Witness w = universal_witness(m, r, uturn, target);
        row.witnesses_replayed += check_witness(m, Configuration{0, 0, 0}, target, w).ok;
      } catch (const std::exception& e) {
        row.error = e.what();
      }
    }
  }
  return row;
}

support::ClaimResult run_universal_claim(const support::ClaimContext& ctx) {
  const std::size_t n = ctx.quick() ? 300 : 2000;
  const std::vector<Row> rows = support::map_items<Row>(
      ctx, "thm-2.2.2 machines", n, [&](std::size_t i) { return run_one(support::derive_seed(ctx.seed, i)); });
  support::CsvTable csv({"machine", "states", "transitions", "planted", "appendix_a", "nine_queries", "failed_step",
                         "appendix_a_seconds", "queries_seconds", "queries", "witnesses", "replayed"});
  std::size_t agree = 0, universal = 0, witnesses = 0, replayed = 0, found = 0;
  double ours = 0, reference = 0;
  std::map<std::string, std::size_t> steps;
  std::string first_error;
  for (std::size_t i = 0; i < n; ++i) {
    const Row& r = rows[i];
    agree += r.ours == r.reference;
    universal += r.reference;
    witnesses += r.witnesses;
    replayed += r.witnesses_replayed;
    found += r.involution_found;
    ours += r.ours_seconds;
    reference += r.reference_seconds;
    steps[to_string(r.step)]++;
    if (first_error.empty() && !r.error.empty()) first_error = r.error;
    csv.add_row({static_cast<long long>(i), static_cast<long long>(r.states), static_cast<long long>(r.transitions),
                 to_string(r.obstruction), r.ours ? "true" : "false", r.reference ? "true" : "false", to_string(r.step),
                 r.ours_seconds, r.reference_seconds, static_cast<long long>(r.queries),
                 static_cast<long long>(r.witnesses), static_cast<long long>(r.witnesses_replayed)});
  }
  csv.write(ctx.artifact("universal.csv"));
  support::ClaimResult res;
  res.artifacts = {"universal.csv"};
  support::Json by_step = support::Json::object();
  for (const auto& [k, v] : steps) by_step[k] = v;
  res.measured = {{"machines", n},           {"agree", agree},
                  {"universal", universal},  {"not_universal", n - universal},
                  {"failed_step", by_step},  {"witnesses", witnesses},
                  {"replayed", replayed},    {"involution_search_found", found},
                  {"appendix_a_seconds_total", ours}, {"queries_seconds_total", reference}};
  res.ours = std::to_string(agree) + "/" + std::to_string(n) + " machines agree with the 9 queries (" +
             std::to_string(universal) + " universal), " + std::to_string(replayed) + "/" + std::to_string(witnesses) +
             " witnesses replay";
  res.comparisons = {
      {"answer of App. A vs 9 reachability queries + graph search", "equal (Thm 2.2.2)",
       std::to_string(agree) + "/" + std::to_string(n) + " equal"},
      {"universal / not universal", "-", std::to_string(universal) + " / " + std::to_string(n - universal)},
      {"witnesses for random targets (|x|,|y| ~ 2^256)", "exist", std::to_string(replayed) + "/" + std::to_string(witnesses) + " replay"},
      {"time: App. A vs queries (total)", "linear vs NP", support::format_measured(ours) + " s vs " + support::format_measured(reference) + " s"},
      {"involution search (conditions 1-2)", "-", std::to_string(found) + "/" + std::to_string(n) + " found"}};
  const bool balanced = universal * 5 >= n && (n - universal) * 5 >= n;
  if (agree == n && replayed == witnesses && found == n) {
    res.verdict = balanced ? support::Verdict::reproduced : support::Verdict::deviates;
    if (!balanced) res.reason = "the random machines are not balanced between universal and not";
  } else {
    res.verdict = support::Verdict::failed;
    res.reason = std::to_string(n - agree) + " disagreements, " + std::to_string(witnesses - replayed) +
                 " witnesses not replayed, " + std::to_string(n - found) + " involutions not found" +
                 (first_error.empty() ? "" : "; first error: " + first_error);
  }
  res.details = "Random machines closed under a random involution (conditions 1-2 of Def. 2.2.4) with planted "
                "zero-displacement U-turn paths (condition 3), half of them with an obstruction planted (parity of x, "
                "gcd of x, a congruence y = c x mod m, an unreachable state). Each is decided by the four steps of "
                "Appendix A and, independently, by a graph search plus the 9 reachability queries of §2.2 with the smt "
                "engine. For every universal machine two random targets with 256-bit counters get a compressed witness, "
                "replayed by the independent checker without expansion.";
  return res;
}

// Best-of-repetitions timing (thread CPU time) of what app-a-linear measures on one machine:
// the flat layout, conditions 1-2, steps 1-4, and beside them the scan of the input and the
// search floor (automata/baselines.hpp).
struct PipelineTimes {
  double layout = 1e300, check = 1e300, decide = 1e300, scan = 1e300, floor = 1e300;
  bool universal = false;
  double total() const { return layout + check + decide; }
};

// Evicts the caches: writes a 64 MB buffer, twice the L3 of the reference machine (sysconf
// reports 256 MB there, lscpu 32 MB: the size is not asked).
class CacheFlusher {
 public:
  CacheFlusher() : buffer_(std::size_t(64) << 20, 1) {}
  void flush() {
    for (std::size_t i = 0; i < buffer_.size(); i += 64) ++buffer_[i];
  }

 private:
  std::vector<unsigned char> buffer_;
};

// The memory a size's runs reuse: the layout and the search floor's arrays.
struct Workspace {
  FlatMachine flat;
  SearchFloor floor;
};

// `runs` runs of the pipeline on `rm`, the best times kept in `best`; the layout and the floor
// are built again in every run, into the memory of the previous one. With a flusher, every run
// (and every baseline) starts with the caches evicted. Returns the total time of the last run.
double time_runs(const RandomUturnMachine& rm, Workspace& work, int runs, CacheFlusher* flusher,
                 PipelineTimes& best) {
  long parity = 0;
  std::size_t reached = 0;
  double total = 0;
  FlatMachine& flat = work.flat;
  for (int run = 0; run < runs; ++run) {
    if (flusher) flusher->flush();
    double t0 = thread_cpu_seconds();
    parity += scan_weights(rm.machine);
    best.scan = std::min(best.scan, thread_cpu_seconds() - t0);
    if (flusher) flusher->flush();
    t0 = thread_cpu_seconds();
    reached += work.floor.run(rm.machine, 0).reached;
    best.floor = std::min(best.floor, thread_cpu_seconds() - t0);
    if (flusher) flusher->flush();
    t0 = thread_cpu_seconds();
    flat.rebuild(rm.machine);
    const double layout = thread_cpu_seconds() - t0;
    t0 = thread_cpu_seconds();
    const InvolutionCheck c = check_involution(flat, rm.involution);
    const double check = thread_cpu_seconds() - t0;
    ensure(c.ok, "app-a-linear: conditions 1-2 fail on a generated machine");
    t0 = thread_cpu_seconds();
    best.universal = decide_universal(flat, 0).universal;
    const double decide = thread_cpu_seconds() - t0;
    best.layout = std::min(best.layout, layout);
    best.check = std::min(best.check, check);
    best.decide = std::min(best.decide, decide);
    total = layout + check + decide;
  }
  ensure(parity >= 0 && reached > 0, "app-a-linear: baselines");
  return total;
}

double spread_of(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) / *std::min_element(v.begin(), v.end());
}

support::ClaimResult run_linear_claim(const support::ClaimContext& ctx) {
  std::vector<std::size_t> sizes = {1000, 3000, 10000, 30000, 100000};
  if (!ctx.quick()) sizes.insert(sizes.end(), {300000, 1000000});
  support::CsvTable csv({"transitions", "states", "layout_seconds", "conditions_1_2_seconds", "appendix_a_seconds",
                         "total_seconds", "nanoseconds_per_transition", "scan_seconds", "ratio_to_scan",
                         "floor_seconds", "ratio_to_floor", "first_run_ns_per_transition", "cold_ns_per_transition",
                         "cold_scan_ns_per_transition", "universal"});
  std::vector<double> xs, ys, per, ratio, scan_per, floor_per, floor_ratio, cold_per, cold_ratio;
  struct Size {
    RandomUturnMachine rm;
    Workspace work;
    int runs = 0;
    double first = 0;
    PipelineTimes warm, cold;
  };
  // The runs of every size interleaved in rounds, so that a busy spell of a shared machine falls
  // on every size alike; in each size at least ~3 million transitions' worth of runs (and 9).
  constexpr int kRounds = 9;
  std::vector<Size> items(sizes.size());
  CacheFlusher flusher;
  support::Progress progress("app-a-linear rounds", kRounds + 2, ctx.progress);
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    support::Rng rng(support::derive_seed(ctx.seed, k));
    RandomUturnSpec spec;
    spec.states = sizes[k] / 10;
    spec.transitions = sizes[k] / 2 - spec.states - spec.states / 2;
    spec.max_weight = 1'000'000;
    items[k].rm = random_uturn_machine(spec, rng);  // not timed
    items[k].runs = static_cast<int>(std::max<std::size_t>(1, 3'000'000 / sizes[k] / kRounds));
    PipelineTimes ignored;
    items[k].first = time_runs(items[k].rm, items[k].work, 1, nullptr, ignored);  // warm-up: maps the memory
  }
  progress.advance();
  for (int round = 0; round < kRounds; ++round, progress.advance())
    for (Size& item : items) time_runs(item.rm, item.work, item.runs, nullptr, item.warm);
  // Cold: best of 3, in the memory the warm runs mapped.
  for (Size& item : items) time_runs(item.rm, item.work, 3, &flusher, item.cold);
  progress.advance();
  for (const Size& item : items) {
    const PipelineTimes& warm = item.warm;
    const PipelineTimes& cold = item.cold;
    const double m = static_cast<double>(item.rm.machine.transition_count());
    xs.push_back(m);
    ys.push_back(warm.total());
    per.push_back(warm.total() / m * 1e9);
    ratio.push_back(warm.total() / warm.scan);
    scan_per.push_back(warm.scan / m * 1e9);
    floor_per.push_back(warm.floor / m * 1e9);
    floor_ratio.push_back(warm.total() / warm.floor);
    cold_per.push_back(cold.total() / m * 1e9);
    cold_ratio.push_back(cold.total() / cold.scan);
    csv.add_row({static_cast<long long>(m), static_cast<long long>(item.rm.machine.state_count()), warm.layout,
                 warm.check, warm.decide, warm.total(), per.back(), warm.scan, ratio.back(), warm.floor, floor_ratio.back(), item.first / m * 1e9,
                 cold_per.back(), cold.scan / m * 1e9, warm.universal ? "true" : "false"});
  }
  progress.finish();
  csv.write(ctx.artifact("linear-time.csv"));
  // Least-squares slope of log(time) against log(size).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double count = static_cast<double>(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double lx = std::log(xs[i]), ly = std::log(ys[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  const double spread = spread_of(per), cold_spread = spread_of(cold_per), scan_spread = spread_of(scan_per);
  const double floor_spread = spread_of(floor_per);
  // The goal (ours; the thesis states O(|(Q,T)|_B) only): App. A's time per transition grows no
  // more than the search floor's, measured in the same loop (spread at most 1.1x the floor's),
  // and stays within 20x of one scan of the input at every size.
  constexpr double kSpreadOverFloor = 1.1, kRatioToScan = 20;
  const double spread_over_floor = spread / floor_spread;
  support::LinePlot plot;
  plot.title = "App. A, the search floor and one scan: time per transition";
  plot.x_label = "transitions";
  plot.y_label = "nanoseconds per transition (log)";
  plot.x_log = plot.y_log = true;
  plot.add("App. A (spread " + support::format_measured(spread) + "x)", xs, per);
  plot.add("search floor (spread " + support::format_measured(floor_spread) + "x)", xs, floor_per);
  plot.add("one scan of the input", xs, scan_per);
  std::vector<double> limit;
  for (double s : scan_per) limit.push_back(kRatioToScan * s);
  plot.add("20x one scan (our bound)", xs, limit, support::Series::Style::line);
  plot.save(ctx.artifact("linear-time.svg"));
  support::ClaimResult res;
  res.artifacts = {"linear-time.csv", "linear-time.svg"};
  const double max_ratio = *std::max_element(ratio.begin(), ratio.end());
  const double min_ratio = *std::min_element(ratio.begin(), ratio.end());
  const double cold_max_ratio = *std::max_element(cold_ratio.begin(), cold_ratio.end());
  res.measured = {{"sizes", xs},
                  {"seconds", ys},
                  {"ns_per_transition", per},
                  {"slope", slope},
                  {"spread", spread},
                  {"ratio_to_scan", ratio},
                  {"max_ratio_to_scan", max_ratio},
                  {"scan_ns_per_transition", scan_per},
                  {"scan_spread", scan_spread},
                  {"floor_ns_per_transition", floor_per},
                  {"floor_spread", floor_spread},
                  {"spread_over_floor_spread", spread_over_floor},
                  {"ratio_to_floor", floor_ratio},
                  {"cold_ns_per_transition", cold_per},
                  {"cold_spread", cold_spread},
                  {"cold_max_ratio_to_scan", cold_max_ratio}};
  res.ours = "slope " + support::format_measured(slope) + "; per-transition time spread " +
             support::format_measured(spread) + "x from " + std::to_string(sizes.front()) + " to " +
             std::to_string(sizes.back()) + " transitions, the search floor's " + support::format_measured(floor_spread) +
             "x (" + support::format_measured(spread_over_floor) + " of it); " + support::format_measured(min_ratio) + "-" +
             support::format_measured(max_ratio) + "x one scan of the input";
  res.comparisons = {{"complexity", "O(|(Q,T)|_B) (Thm 2.2.2)", "log-log slope " + support::format_measured(slope)},
                     {"time per transition, max / min, over the search floor's (measured in the same loop)",
                      "constant (our target: App. A's spread at most 1.1x the floor's)",
                      support::format_measured(spread) + "x / " + support::format_measured(floor_spread) + "x = " +
                          support::format_measured(spread_over_floor)},
                     {"time / one scan of the input (largest ratio over the sizes)", "O(1) (our target: within 20x at every size)",
                      support::format_measured(max_ratio)},
                     {"time at the largest size", "10^6 transitions < 2 s (our target)",
                      support::format_measured(ys.back()) + " s at " + std::to_string(static_cast<long long>(xs.back()))},
                     {"one scan of the input alone, time per transition max / min (not part of the verdict)", "-",
                      support::format_measured(scan_spread)},
                     {"caches evicted before every run: max / min, largest ratio to a cold scan (not part of the verdict)",
                      "-", support::format_measured(cold_spread) + ", " + support::format_measured(cold_max_ratio) + "x"}};
  const bool flat = spread_over_floor <= kSpreadOverFloor, near_scan = max_ratio <= kRatioToScan;
  const bool fast = ctx.quick() || ys.back() < 2;
  res.verdict = flat && near_scan && fast ? support::Verdict::reproduced : support::Verdict::deviates;
  if (!flat)
    res.reason = "time per transition varies by " + support::format_measured(spread) + "x over the range, " +
                 support::format_measured(spread_over_floor) + " times the search floor's " +
                 support::format_measured(floor_spread) + "x (our target: at most 1.1 times)";
  if (!near_scan)
    res.reason += std::string(res.reason.empty() ? "" : "; ") + "up to " + support::format_measured(max_ratio) +
                  "x one scan of the input (our target: within 20x)";
  if (!fast)
    res.reason += std::string(res.reason.empty() ? "" : "; ") + support::format_measured(ys.back()) +
                  " s at the largest size (our target: < 2 s)";
  res.details = "Random U-turn machines with weights up to 10^6, one tenth as many states as transitions. Timed: the "
                "flat layout of the machine (compressed sparse rows, automata/flat_machine.hpp), the exact check of "
                "conditions 1-2 of Def. 2.2.4 (direct scans pair by pair {q, q^T}) and the four steps of Appendix A; "
                "thread CPU time, best of at least 9 runs after a warm-up run, the runs of all sizes interleaved in 9 "
                "rounds, the layout rebuilt every run into the memory of the previous one (the warm-up's time, which "
                "includes mapping fresh pages, is in the CSV). "
                "Baselines, timed the same way in the same loop: one scan reading the parity of both weights of every "
                "transition, and the search floor (automata/baselines.hpp): one read of the machine, a counting sort "
                "of its edges by source and one breadth-first search, a strict subset of App. A's work. How much the "
                "floor's time per transition grows is what the memory hierarchy imposes on any linear-time search of "
                "these machines; the verdict asks App. A to grow no more than 1.1 times as much, and to stay within "
                "20x of the scan at every size. For reference only: the same best of 3 runs with the caches evicted "
                "before every run (every size then reads its input from memory), and the spread of the scan alone.";
  return res;
}
}  // namespace

support::Claim universal_claim() {
  return {"thm-2.2.2", "§2.2.2, Thm 2.2.2, App. A", "universal reachability with U-turns",
          "For machines with the U-turn property, universal reachability is decided in linear time; equivalently "
          "to the 9 reachability queries of §2.2 plus a graph search",
          run_universal_claim};
}

support::Claim linear_time_claim() {
  return {"app-a-linear", "App. A", "universal reachability in linear time",
          "The algorithm of Appendix A runs in time O(|(Q,T)|_B)", run_linear_claim};
}

}  // namespace footlab::automata
