// Claim thm-2.3.1: the conversion of §2.3.1 turns a Minsky machine with zero tests into a
// machine with zero-test guards on its configurations that passes through the same
// configurations, step for step (so reachability with such guards is undecidable).
#include "automata/claims_ii.hpp"
#include "automata/guarded_figure.hpp"
#include "automata/minsky.hpp"
#include "support/csv.hpp"
#include "support/rng.hpp"

namespace footlab::automata {

namespace {
struct Case {
  std::string name;
  MinskyProgram program;
  MinskyConfiguration from;
  std::uint64_t steps;
  // The expected final x when the program halts (-1: no expectation).
  long expected_x = -1;
};

support::ClaimResult run_zero_test_claim(const support::ClaimContext& ctx) {
  std::vector<Case> cases;
  for (auto [a, b] : {std::pair{3, 4}, {0, 5}, {7, 0}, {12, 9}})
    cases.push_back({"addition", minsky_addition(), {0, a, b}, 1000, a + b});
  for (int a : {0, 1, 6, 11}) cases.push_back({"doubling", minsky_doubling(), {0, a, 0}, 1000, 2 * a});
  for (int a : {0, 4, 9}) cases.push_back({"multiply-by-3", minsky_multiply(3), {0, a, 0}, 1000, 3 * a});
  for (int a : {2, 5}) cases.push_back({"multiply-by-7", minsky_multiply(7), {0, a, 0}, 2000, 7 * a});
  cases.push_back({"never-halts", minsky_forever(), {0, 0, 0}, std::uint64_t{ctx.quick() ? 2000u : 100000u}, -1});
  support::Rng rng(ctx.seed);
  const std::size_t random = ctx.quick() ? 200 : 2000;
  for (std::size_t i = 0; i < random; ++i) {
    const std::size_t size = 3 + rng.below(10);
    MinskyProgram p = minsky_random(size, rng);
    MinskyConfiguration from{static_cast<std::size_t>(rng.below(size)), static_cast<long>(rng.below(6)),
                             static_cast<long>(rng.below(6))};
    cases.push_back({"random-" + std::to_string(i), std::move(p), std::move(from), 500, -1});
  }
  support::CsvTable csv({"program", "instructions", "guarded_states", "x0", "y0", "minsky_steps", "stop", "final_x",
                         "agree", "result_as_expected"});
  std::size_t agree = 0, expected_ok = 0, expected_total = 0, halted = 0;
  std::string first_failure;
  for (const Case& c : cases) {
    const GuardedMachine g = minsky_to_guarded(c.program);
    const std::string failure = compare_runs(c.program, g, c.from, c.steps);
    const MinskyRun run = run_minsky(c.program, c.from, c.steps);
    const bool same = failure.empty();
    agree += same;
    if (!same && first_failure.empty()) first_failure = c.name + ": " + failure;
    halted += run.stop == MinskyRun::Stop::halted;
    bool as_expected = true;
    if (c.expected_x >= 0) {
      ++expected_total;
      as_expected = run.stop == MinskyRun::Stop::halted && run.trace.back().x == c.expected_x;
      expected_ok += as_expected;
    } else if (c.name == "never-halts") {
      ++expected_total;
      as_expected = run.stop == MinskyRun::Stop::steps;
      expected_ok += as_expected;
    }
    csv.add_row({c.name, static_cast<long long>(c.program.instructions.size()),
                 static_cast<long long>(g.machine.state_count()), c.from.x.get_str(), c.from.y.get_str(),
                 static_cast<long long>(run.trace.size() - 1), to_string(run.stop), run.trace.back().x.get_str(),
                 same ? "true" : "false", as_expected ? "true" : "false"});
  }
  csv.write(ctx.artifact("zero-test-runs.csv"));
  const Machine fig = fig_2_6_machine();
  draw_guard_obstacles(fig, guards_from_json(fig, fig.guards, "Fig. 2.6"), 5, ctx.artifact("fig-2.6-guards.svg"));
  support::ClaimResult res;
  res.artifacts = {"zero-test-runs.csv", "fig-2.6-guards.svg"};
  const std::size_t n = cases.size();
  res.measured = {{"programs", n}, {"agree", agree}, {"halted", halted}, {"expected_results", expected_ok},
                  {"expected_total", expected_total}};
  res.ours = std::to_string(agree) + "/" + std::to_string(n) + " runs identical step for step (" +
             std::to_string(halted) + " halt); " + std::to_string(expected_ok) + "/" + std::to_string(expected_total) +
             " programs compute their function";
  res.comparisons = {{"Minsky run vs guarded-machine run", "same configurations (proof of Thm 2.3.1)",
                      std::to_string(agree) + "/" + std::to_string(n) + " identical"},
                     {"addition, doubling, multiplication by 3 and 7, a non-halting loop", "-",
                      std::to_string(expected_ok) + "/" + std::to_string(expected_total) + " correct"}};
  if (agree == n && expected_ok == expected_total) {
    res.verdict = support::Verdict::reproduced;
  } else {
    res.verdict = support::Verdict::failed;
    res.reason = first_failure.empty() ? "a program does not compute its function" : first_failure;
  }
  res.details = "Every Minsky transition (q, phi, (a, b), q') becomes a state q_t guarded by phi with transitions "
                "(q, 0, 0, q_t) and (q_t, a, b, q'). Minsky configuration i must equal guarded configuration 2i, the "
                "guarded machine must have exactly one enabled transition at every step, and both must stop together. "
                "Two counters hold one operand of a product, so multiplication is by constants. The figure draws the "
                "guards of the machine of Fig. 2.6 as obstacles, one panel per posture.";
  return res;
}
}  // namespace

support::Claim zero_test_claim() {
  return {"thm-2.3.1", "§2.3.1, Thm 2.3.1, Fig. 2.6", "zero-test guards simulate Minsky machines",
          "Reachability with zero-test guards on configurations is undecidable: the conversion of §2.3.1 simulates any "
          "2-counter machine with zero tests",
          run_zero_test_claim};
}

}  // namespace footlab::automata
