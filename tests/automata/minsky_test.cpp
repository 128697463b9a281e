#include <gtest/gtest.h>

#include "automata/minsky.hpp"
#include "support/error.hpp"
#include "tests/automata/uturn_helpers.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {
using testing::temp_file;

TEST(Minsky, ProgramsComputeTheirFunctions) {
  MinskyRun r = run_minsky(minsky_addition(), {0, 4, 7}, 1000);
  EXPECT_EQ(r.stop, MinskyRun::Stop::halted);
  EXPECT_EQ(r.trace.back().x, 11);
  EXPECT_EQ(r.trace.back().y, 0);
  r = run_minsky(minsky_doubling(), {0, 6, 0}, 1000);
  EXPECT_EQ(r.trace.back().x, 12);
  r = run_minsky(minsky_multiply(5), {0, 3, 0}, 1000);
  EXPECT_EQ(r.trace.back().x, 15);
  r = run_minsky(minsky_forever(), {0, 0, 0}, 50);
  EXPECT_EQ(r.stop, MinskyRun::Stop::steps);
  EXPECT_EQ(r.trace.back().x, 50);
}

TEST(Minsky, ConversionFollowsTheProgramStepForStep) {
  for (const MinskyProgram& p : {minsky_addition(), minsky_doubling(), minsky_multiply(3), minsky_forever()}) {
    const GuardedMachine g = minsky_to_guarded(p);
    EXPECT_EQ(compare_runs(p, g, {0, 3, 2}, 300), "");
  }
  support::Rng rng(7);
  for (int i = 0; i < 100; ++i) {
    const MinskyProgram p = minsky_random(6, rng);
    EXPECT_EQ(compare_runs(p, minsky_to_guarded(p), {0, 2, 1}, 200), "") << i;
  }
}

TEST(Minsky, DecrementAtZeroBlocksBothInterpreters) {
  const support::Json j = support::parse_json(
      R"({"instructions": [{"label": "a", "op": "dec", "counter": "y", "next": "b"}, {"label": "b", "op": "halt"}]})", "t");
  const MinskyProgram p = minsky_from_json(support::JsonField(j, "p.json"));
  EXPECT_EQ(run_minsky(p, {0, 0, 0}, 10).stop, MinskyRun::Stop::blocked);
  const GuardedMachine g = minsky_to_guarded(p);
  EXPECT_EQ(run_guarded(g.machine, g.guards, {0, 0, 0}, 10).stop, GuardedRun::Stop::halted);
  EXPECT_EQ(compare_runs(p, g, {0, 0, 0}, 10), "");
  // A tampered guard (dec allowed at zero) makes the runs differ.
  GuardedMachine tampered = g;
  tampered.guards.of_state[*g.machine.find_state("a.dec")].kind = StateGuard::Kind::none;
  EXPECT_NE(compare_runs(p, tampered, {0, 0, 0}, 10), "");
}

TEST(Minsky, MalformedPrograms) {
  for (const char* text : {R"({"instructions": [{"label": "a", "op": "inc", "counter": "x", "next": "zz"}]})",
                           R"({"instructions": [{"label": "a", "op": "mul", "counter": "x", "next": "a"}]})",
                           R"({"instructions": [{"label": "a", "op": "inc", "counter": "z", "next": "a"}]})",
                           R"({"instructions": [{"label": "a", "op": "halt"}, {"label": "a", "op": "halt"}]})"}) {
    const support::Json j = support::parse_json(text, "t");
    EXPECT_THROW(minsky_from_json(support::JsonField(j, "p.json")), InputError) << text;
  }
}

TEST(MinskyCli, FromMinskyThenRun) {
  const std::string program = temp_file("add.json", minsky_to_json(minsky_addition()).dump());
  const std::string out = program + ".guarded.json";
  auto r = footlab::testing::run_cli("2cm from-minsky " + program + " -o " + out + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = footlab::testing::run_cli("2cm run " + out + " --from loop,2,3 --steps 100 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json j = support::parse_json(r.out, "out");
  EXPECT_EQ(j["stop"], "halted");
  EXPECT_EQ(j["trace"].back()[0], "halt");
  EXPECT_EQ(j["trace"].back()[1], "5");
  r = footlab::testing::run_cli("2cm run " + program + " --from loop,2,3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(support::parse_json(r.out, "out")["trace"].back()[1], "5");
}

}  // namespace
}  // namespace footlab::automata
