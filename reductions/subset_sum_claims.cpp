#include "reductions/subset_sum_claims.hpp"

#include <algorithm>
#include <map>

#include "automata/reach.hpp"
#include "reductions/subset_sum_random.hpp"
#include "reductions/subset_sum_solver.hpp"
#include "support/csv.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {

namespace {

// Z3's resource units (rlimit) per query, about 13 s on a 2.1 GHz core: far above what the
// instances of the family need, and a bound on the claim's time if one of them turns hard.
// An exhausted budget is counted as unknown, never as a "no".
constexpr std::uint64_t kBudget = 20'000'000;

struct Row {
  RandomSubsetSum generated;
  SubsetSumAnswer oracle;
  bool reachable = false, unknown = false, decoded_ok = false;
  std::uint64_t resources = 0;
  std::string method;
  double seconds = 0;
};

support::ClaimResult run_thm_221(const support::ClaimContext& ctx) {
  const std::size_t n = ctx.quick() ? 200 : 1000;
  std::vector<Row> rows(n);
  support::for_each_item(ctx, "thm-2.2.1 instances", n, [&](std::size_t i) {
    Row& row = rows[i];
    row.generated = random_subset_sum(ctx.seed, i);
    const SubsetSumInstance& in = row.generated.instance;
    row.oracle = solve_subset_sum(in);
    const SubsetSumReduction red = reduce_subset_sum(in);
    automata::ReachQuery q{&red.machine, red.source, red.target};
    q.budget = kBudget;
    const automata::ReachResult r = automata::reach(q);
    row.reachable = r.reachable;
    row.unknown = r.unknown;
    row.resources = r.stats.resources;
    row.method = r.stats.method;
    row.seconds = r.stats.seconds;
    if (r.witness) {
      const auto chosen = decode_subset(in, *r.witness);
      row.decoded_ok = chosen && subset_total(in, *chosen) == in.target;
    }
  });

  support::CsvTable table({"index", "kind", "bits", "items", "oracle", "oracle_method", "smt", "smt_method",
                           "witness_decodes", "seconds", "z3_resources"});
  std::size_t agree = 0, yes = 0, no = 0, decoded = 0, unknown = 0;
  std::uint64_t max_resources = 0;
  std::map<unsigned, std::size_t> per_bits;
  double max_seconds = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Row& r = rows[i];
    const bool ok = !r.unknown && r.reachable == r.oracle.yes && (!r.reachable || r.decoded_ok);
    agree += ok;
    unknown += r.unknown;
    max_resources = std::max(max_resources, r.resources);
    (r.oracle.yes ? yes : no) += 1;
    decoded += r.decoded_ok;
    per_bits[r.generated.bits] += 1;
    max_seconds = std::max(max_seconds, r.seconds);
    table.add_row({static_cast<long long>(i), r.generated.kind, static_cast<long long>(r.generated.bits),
                   static_cast<long long>(r.generated.instance.items.size()), r.oracle.yes ? "yes" : "no",
                   r.oracle.method, r.unknown ? "unknown" : r.reachable ? "yes" : "no", r.method,
                   r.reachable ? (r.decoded_ok ? "yes" : "NO") : "-", r.seconds,
                   static_cast<long long>(r.resources)});
  }
  table.write(ctx.artifact("thm-2.2.1-instances.csv"));

  support::ClaimResult res;
  res.artifacts = {"thm-2.2.1-instances.csv"};
  res.ours = std::to_string(agree) + "/" + std::to_string(n) + " instances agree (" + std::to_string(yes) +
             " yes, " + std::to_string(no) + " no, 8-256 bits, " + std::to_string(unknown) + " unknown); every yes-witness decodes to a subset summing to b";
  res.comparisons = {
      {"reachability of (q_p, b, 0) = SUBSET-SUM answer", "always (Fig. 2.5)",
       std::to_string(agree) + "/" + std::to_string(n)},
      {"yes / no instances", "both", std::to_string(yes) + " / " + std::to_string(no)},
      {"witnesses decoding to a solution", "every yes", std::to_string(decoded) + "/" + std::to_string(yes)},
      {"unknown (Z3 budget of " + std::to_string(kBudget) + " rlimit units exhausted)", "-", std::to_string(unknown)},
  };
  res.measured = {{"instances", n}, {"agree", agree}, {"yes", yes}, {"no", no}, {"decoded", decoded}, {"max_smt_seconds", max_seconds},
                  {"unknown", unknown}, {"budget", kBudget}, {"max_z3_resources", max_resources}};
  res.details =
      "Each instance is reduced to the machine of Fig. 2.5 (states q0..qp; from q_{i-1} to q_i a transition "
      "(a_i, 0) and a transition (0, 0)) and the query (q0,0,0) -> (qp,b,0) is decided by engine smt (the machine "
      "is acyclic, so the Z3 Parikh encoding decides). The independent solver uses dynamic programming (8-bit "
      "numbers), a gcd obstruction (items all multiples of 3, b not) or meet-in-the-middle with exact big "
      "integers. Kinds: planted subsets (yes), random targets (mostly no for large numbers), gcd-obstructed "
      "(no, 5-12 items; Z3 needs seconds beyond that). Every query has a budget of Z3 resource units (rlimit, "
      "deterministic): an exhausted budget is counted as unknown, apart from the agreeing answers.";
  const bool both = yes >= n / 10 && no >= n / 10;
  if (agree == n && both) res.verdict = support::Verdict::reproduced;
  else if (agree == n) {
    res.verdict = support::Verdict::deviates;
    res.reason = "one answer is under-represented";
  } else if (agree + unknown == n) {
    res.verdict = support::Verdict::deviates;
    res.reason = std::to_string(unknown) + " instances exhausted the Z3 budget (unknown)";
  } else {
    res.verdict = support::Verdict::failed;
    res.reason = std::to_string(n - agree - unknown) + " instances disagree" +
                 (unknown ? ", " + std::to_string(unknown) + " unknown" : "");
  }
  return res;
}

}  // namespace

std::vector<support::Claim> subset_sum_claims() {
  return {support::Claim{"thm-2.2.1", "§2.2.1, Def. 2.2.3, Fig. 2.5, Thm 2.2.1", "SUBSET-SUM reduces to reachability",
                         "(q_p, b, 0) is reachable from (q0, 0, 0) in the machine of Fig. 2.5 iff the SUBSET-SUM "
                         "instance ({a_1..a_p}, b) has a solution; reachability is NP-complete",
                         run_thm_221}};
}

std::vector<support::Experiment> subset_sum_experiments() {
  support::Experiment reach;
  reach.name = "subset-sum.reach";
  reach.description =
      "A random SUBSET-SUM instance reduced to the machine of Fig. 2.5 and decided by the smt engine within a budget "
      "of Z3 resource units and a time limit; an exhausted limit is the answer unknown";
  reach.defaults = {{"items", 16}, {"bits", 256}, {"target", "random"}, {"budget", 5000000}, {"time_limit", 0.0}};
  reach.run = [](const support::JsonField& params, std::uint64_t seed) {
    const std::int64_t items = params["items"].as_int64(), bits = params["bits"].as_int64();
    if (items < 1 || items > 200) params["items"].fail("must be in 1..200");
    if (bits < 1 || bits > 4096) params["bits"].fail("must be in 1..4096");
    const std::string target = params["target"].as_string();
    if (target != "random" && target != "planted") params["target"].fail("expected random or planted");
    const std::int64_t budget = params["budget"].as_int64();
    if (budget < 0) params["budget"].fail("must be >= 0 (0: no budget)");
    const double time_limit = params["time_limit"].as_double();
    if (time_limit < 0) params["time_limit"].fail("must be >= 0 seconds (0: no limit)");
    support::Rng rng(seed);
    auto random_number = [&] {  // uniform in [0, 2^bits)
      BigInt v = 0;
      for (std::int64_t done = 0; done < bits; done += 32) v = (v << 32) + static_cast<unsigned long>(rng.next() >> 32);
      return BigInt(v % (BigInt(1) << static_cast<unsigned long>(bits)));
    };
    SubsetSumInstance in;
    BigInt total = 0, planted = 0;
    for (std::int64_t i = 0; i < items; ++i) {
      in.items.push_back(random_number());
      total += in.items.back();
      if (rng.coin(0.5)) planted += in.items.back();
    }
    in.target = target == "planted" ? planted : BigInt(random_number() % (total + 1));
    const SubsetSumReduction red = reduce_subset_sum(in);
    automata::ReachQuery q{&red.machine, red.source, red.target};
    q.budget = static_cast<std::uint64_t>(budget);
    q.time_limit = time_limit;
    const automata::ReachResult r = automata::reach(q);
    support::Json metrics = {{"answer", automata::answer_text(r)},
                             {"unknown", r.unknown ? 1 : 0},
                             {"resources", r.stats.resources},
                             {"seconds", r.stats.seconds}};
    metrics["agrees"] = nullptr;
    if (!r.unknown && items <= 36) metrics["agrees"] = solve_subset_sum(in).yes == r.reachable ? 1 : 0;
    return metrics;
  };
  return {reach};
}

}  // namespace footlab::reductions
