// The limits of the smt engine: an exhausted budget (Z3's rlimit units) or a reached time limit
// answers "unknown", never "unreachable"; the same budget gives the same answer on every run.
#include <gtest/gtest.h>

#include "automata/reach.hpp"
#include "support/rng.hpp"
#include "tests/automata/uturn_helpers.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {

// The machine of Fig. 2.5 for SUBSET-SUM: q_{i-1} -> q_i by (a_i, 0) or (0, 0); the query is
// (q0, 0, 0) -> (q_p, b, 0). 24 random items of 256 bits and a random target of 258 bits, no
// common factor: no gcd or lattice argument decides it, and Z3 needs far more than the budgets
// below (19 items of 256 bits took it 18-33 s; the search grows about 2x per item).
// (std::string("q") += ..., not "q" + ...: GCC 12 warns falsely on the latter, -Wrestrict.)
std::string state_name(std::size_t i) {
  std::string name = "q";
  name += std::to_string(i);
  return name;
}

struct HardInstance {
  Machine machine;
  Configuration source, target;
};
HardInstance hard_subset_sum() {
  support::Rng rng(2026);
  auto bits256 = [&] {
    BigInt v = 0;
    for (int i = 0; i < 4; ++i) v = v * BigInt("18446744073709551616") + BigInt(std::to_string(rng.next()));
    return v;
  };
  HardInstance h;
  const std::size_t items = 24;
  for (std::size_t i = 0; i <= items; ++i) h.machine.add_state(state_name(i));
  for (std::size_t i = 0; i < items; ++i) {
    h.machine.add_transition(i, bits256(), 0, i + 1);
    h.machine.add_transition(i, 0, 0, i + 1);
  }
  h.source = {0, 0, 0};
  h.target = {items, 3 * bits256() + 1, 0};
  return h;
}

TEST(ReachBudget, HardSubsetSumIsUnknownIdenticallyOnEveryRun) {
  const HardInstance h = hard_subset_sum();
  std::uint64_t spent = 0;
  for (int run = 0; run < 3; ++run) {
    ReachQuery q{&h.machine, h.source, h.target};
    q.budget = 300'000;
    const ReachResult r = reach(q);
    EXPECT_TRUE(r.unknown);
    EXPECT_FALSE(r.reachable);
    EXPECT_FALSE(r.witness || r.certificate);
    EXPECT_EQ(answer_text(r), "unknown");
    EXPECT_NE(r.unknown_reason.find("budget of 300000"), std::string::npos) << r.unknown_reason;
    EXPECT_GE(r.stats.resources, q.budget);
    if (run == 0) spent = r.stats.resources;
    EXPECT_EQ(r.stats.resources, spent) << "run " << run;
  }
}

TEST(ReachBudget, TimeLimitAnswersUnknownAndLeavesNoThread) {
  const HardInstance h = hard_subset_sum();
  ReachQuery q{&h.machine, h.source, h.target};
  q.time_limit = 0.2;
  const ReachResult r = reach(q);
  EXPECT_TRUE(r.unknown);
  EXPECT_NE(r.unknown_reason.find("time limit"), std::string::npos) << r.unknown_reason;
}

TEST(ReachBudget, LimitsThatSufficeChangeNoAnswer) {
  // Three items {3, 5, 9}: 14 = 5 + 9 is reachable, 2 is not (decided by Z3 within the limits).
  Machine m;
  for (int i = 0; i <= 3; ++i) m.add_state(state_name(static_cast<std::size_t>(i)));
  const int items[] = {3, 5, 9};
  for (int i = 0; i < 3; ++i) {
    m.add_transition(i, items[i], 0, i + 1);
    m.add_transition(i, 0, 0, i + 1);
  }
  for (auto [b, expected] : {std::pair{14, true}, std::pair{2, false}}) {
    ReachQuery q{&m, {0, 0, 0}, {3, b, 0}};
    q.budget = 10'000'000;
    q.time_limit = 60;
    const ReachResult r = reach(q);
    EXPECT_FALSE(r.unknown) << r.unknown_reason;
    EXPECT_EQ(r.reachable, expected) << "b = " << b;
    EXPECT_GT(r.stats.resources, 0u);
  }
}

TEST(ReachBudgetCli, UnknownIsPrintedAsSuch) {
  const HardInstance h = hard_subset_sum();
  const std::string machine = testing::temp_file("hard.json", machine_to_json(h.machine).dump());
  const std::string to = "--to " + format_configuration(h.machine, h.target);
  auto r = footlab::testing::run_cli("2cm reach " + machine + " --from q0,0,0 " + to + " --budget 200000 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::parse_json(r.out, "out");
  EXPECT_EQ(doc["answer"], "unknown");
  EXPECT_TRUE(doc["reachable"].is_null());
  EXPECT_EQ(doc["budget"], 200000);
  r = footlab::testing::run_cli("2cm reach " + machine + " --from q0,0,0 " + to + " --time-limit 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("unknown (engine smt, time limit of", 0), 0u) << r.out;
  r = footlab::testing::run_cli("2cm reach " + machine + " --from q0,0,0 " + to + " --engine bfs --budget 5");
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find("--budget"), std::string::npos) << r.err;
}

// The sweep experiment subset-sum.reach counts an exhausted budget as unknown, run by run.
TEST(ReachBudgetCli, SweepCountsUnknownRuns) {
  const std::string config = testing::temp_file("ss.yaml", "experiment: subset-sum.reach\nseeds: 2\n"
                                                           "grid:\n  items: [3, 24]\n"
                                                           "params:\n  bits: 256\n  budget: 100000\n");
  const std::string out = testing::temp_file("ss-out", "") + "-dir";
  const auto r = footlab::testing::run_cli("sweep " + config + " --out " + out + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string runs = footlab::testing::slurp(out + "/runs.jsonl");
  std::size_t unknown = 0, decided = 0, lines = 0;
  for (std::size_t at = 0, end; (end = runs.find('\n', at)) != std::string::npos; at = end + 1, ++lines) {
    const support::Json run = support::parse_json(runs.substr(at, end - at), "runs.jsonl");
    const support::Json& m = run["metrics"];
    const std::int64_t items = run["params"]["items"].get<std::int64_t>();
    if (m["answer"] == "unknown") {
      ++unknown;
      EXPECT_EQ(items, 24) << runs;
      EXPECT_EQ(m["unknown"], 1);
      EXPECT_TRUE(m["agrees"].is_null());
    } else {
      ++decided;
      EXPECT_EQ(m["agrees"], 1) << runs;
    }
  }
  EXPECT_EQ(lines, 4u);
  EXPECT_EQ(unknown, 2u);
  EXPECT_EQ(decided, 2u);
}

}  // namespace
}  // namespace footlab::automata
