#include <gtest/gtest.h>

#include "automata/guarded.hpp"
#include "support/error.hpp"
#include "tests/automata/uturn_helpers.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {
using testing::machine_from_text;
using testing::temp_file;

TEST(Guards, FormulaGrammar) {
  const GuardFormula f = parse_guard_formula("x = 0 & !(y=0)", "f");
  EXPECT_TRUE(f.holds(0, 3));
  EXPECT_FALSE(f.holds(0, 0));
  EXPECT_FALSE(f.holds(1, 3));
  EXPECT_TRUE(parse_guard_formula("true", "f").holds(5, 5));
  EXPECT_TRUE(parse_guard_formula("x!=0 & y!=0", "f").holds(-1, 2));
  EXPECT_FALSE(parse_guard_formula("!!(x=0)", "f").holds(1, 0));
  EXPECT_EQ(parse_guard_formula(f.str(), "f").str(), f.str());
  for (const char* bad : {"x=1", "x=0 &", "(x=0", "y=0 | x=0", ""}) EXPECT_THROW(parse_guard_formula(bad, "f"), InputError) << bad;
}

TEST(Guards, UnknownStateAndBadPointsNameThePath) {
  const Machine m = machine_from_text(R"({"states": ["q"], "transitions": [], "guards": {"zz": [[0, 0]]}})");
  try {
    machine_guards(m, "m.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.json: guards.zz"), std::string::npos) << e.what();
  }
  const Machine bad = machine_from_text(R"({"states": ["q"], "transitions": [], "guards": {"q": [[0, "a"]]}})");
  EXPECT_THROW(machine_guards(bad, "m.json"), InputError);
  const Machine neither = machine_from_text(R"({"states": ["q"], "transitions": [], "guards": {"q": 3}})");
  EXPECT_THROW(machine_guards(neither, "m.json"), InputError);
}

TEST(Guards, WitnessHittingAFiniteGuardInsideARepetitionIsRejected) {
  const Machine m = machine_from_text(R"({"states": ["q"], "transitions": [["q",1,0,"q"]], "guards": {"q": [[5, 0]]}})");
  const Guards g = machine_guards(m, "m.json");
  const Witness short_run{{}, {CycleInsertion{0, {0}, 4}}};
  EXPECT_TRUE(check_guarded_witness(m, g, {0, 0, 0}, {0, 4, 0}, short_run).ok);
  const Witness long_run{{}, {CycleInsertion{0, {0}, 10}}};
  const WitnessCheck c = check_guarded_witness(m, g, {0, 0, 0}, {0, 10, 0}, long_run);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("forbidden"), std::string::npos);
  // Huge repetition counts are never expanded.
  const Witness far{{}, {CycleInsertion{0, {0}, BigInt("1000000000000000000000")}}};
  EXPECT_TRUE(check_guarded_witness(m, g, {0, 6, 0}, {0, BigInt("1000000000000000000006"), 0}, far).ok);
  EXPECT_FALSE(check_guarded_witness(m, g, {0, -BigInt("999999999999999999990"), 0}, {0, 10, 0}, far).ok);
}

TEST(Guards, WitnessCrossingAZeroTestGuardIsRejected) {
  const Machine m = machine_from_text(R"({"states": ["q"], "transitions": [["q",2,0,"q"]], "guards": {"q": "x!=0"}})");
  const Guards g = machine_guards(m, "m.json");
  const Witness w{{}, {CycleInsertion{0, {0}, 5}}};
  EXPECT_FALSE(check_guarded_witness(m, g, {0, -4, 0}, {0, 6, 0}, w).ok);  // passes x = 0
  EXPECT_TRUE(check_guarded_witness(m, g, {0, -3, 0}, {0, 7, 0}, w).ok);   // odd x: never 0
}

TEST(Guards, RunStopsWhenNondeterministicOrHalted) {
  const Machine m = machine_from_text(
      R"({"states": ["a","b","c"], "transitions": [["a",1,0,"b"],["b",0,0,"c"],["b",0,0,"a"]], "guards": {"a": "x=0"}})");
  const Guards g = machine_guards(m, "m.json");
  GuardedRun r = run_guarded(m, g, {0, 0, 0}, 10);
  EXPECT_EQ(r.stop, GuardedRun::Stop::halted);  // b -> a is forbidden at x = 1, c is a dead end
  EXPECT_EQ(r.trace.size(), 3u);
  EXPECT_THROW(run_guarded(m, g, {0, 1, 0}, 10), InputError);
  const Machine two = machine_from_text(R"({"states": ["a"], "transitions": [["a",1,0,"a"],["a",0,1,"a"]]})");
  r = run_guarded(two, machine_guards(two, "t"), {0, 0, 0}, 10);
  EXPECT_EQ(r.stop, GuardedRun::Stop::nondeterministic);
  EXPECT_EQ(r.choices.size(), 2u);
}

TEST(GuardsCli, RunGuardedMachine) {
  const std::string f = temp_file("g.json", R"({"states": ["q"], "transitions": [["q",1,0,"q"]], "guards": {"q": [[3, 0]]}})");
  auto r = footlab::testing::run_cli("2cm run " + f + " --from q,0,0 --steps 10 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json j = support::parse_json(r.out, "out");
  EXPECT_EQ(j["stop"], "halted");
  EXPECT_EQ(j["steps"], 2);
  const std::string bad = temp_file("b.json", R"({"states": ["q"], "transitions": [], "guards": {"p": "x=0"}})");
  r = footlab::testing::run_cli("2cm run " + bad + " --from q,0,0");
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(r)) << r.err;
}

}  // namespace
}  // namespace footlab::automata
