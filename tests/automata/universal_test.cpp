#include <gtest/gtest.h>

#include "automata/reach.hpp"
#include "automata/universal.hpp"
#include "automata/uturn_random.hpp"
#include "automata/witness_check.hpp"
#include "tests/automata/uturn_helpers.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {
using testing::machine_from_text;
using testing::temp_file;

// One self-paired state with the given steps and their negatives.
Machine single_state(std::vector<std::pair<int, int>> steps) {
  Machine m;
  m.add_state("q");
  for (auto [x, y] : steps) {
    m.add_transition(0, x, y, 0);
    m.add_transition(0, -x, -y, 0);
  }
  m.uturn = Involution{0};
  return m;
}

TEST(Universal, FourUnitStepsAreUniversalWithReplayingWitnesses) {
  const Machine m = machine_from_text(testing::kFourSteps);
  const UniversalResult r = decide_universal(m, 0);
  ASSERT_TRUE(r.universal) << r.reason;
  UturnPaths uturn(m, {0});
  const Configuration target{0, BigInt("1000000000000000000000000000007"), BigInt("-99999999999999999999")};
  const Witness w = universal_witness(m, r, uturn, target);
  EXPECT_TRUE(check_witness(m, {0, 0, 0}, target, w).ok);
  EXPECT_LE(w.cycles.size(), 6u);
  Witness tampered = w;
  tampered.cycles[0].repetitions += 1;
  EXPECT_FALSE(check_witness(m, {0, 0, 0}, target, tampered).ok);
}

TEST(Universal, UnreachableState) {
  const Machine m = machine_from_text(
      R"({"states": ["q", "z"], "transitions": [["q",1,0,"q"],["q",-1,0,"q"],["q",0,1,"q"],["q",0,-1,"q"],["z",1,1,"q"],["z",-1,-1,"q"]]})");
  const UniversalResult r = decide_universal(m, 0);
  EXPECT_FALSE(r.universal);
  EXPECT_EQ(r.failed_step, UniversalStep::unreachable_state);
  EXPECT_NE(r.reason.find("state z"), std::string::npos) << r.reason;
  // From z, q is reachable but z is not in its component: universality is decided on q's
  // component... and z itself is never re-entered, so (z, 1, 0) is unreachable.
  EXPECT_FALSE(decide_universal(m, 1).universal);
}

// From z both states are reachable, but q never comes back to z: z's component is {z}, with its
// two loops inside; the four transitions into q and q's own loops are outside.
TEST(Universal, ComponentCountsTheTransitionsInsideIt) {
  const Machine m = machine_from_text(
      R"({"states": ["q", "z"], "transitions": [["q",1,0,"q"],["q",-1,0,"q"],["z",1,0,"z"],["z",0,1,"z"],)"
      R"(["z",1,1,"q"],["z",-1,-1,"q"]]})");
  const UniversalResult r = decide_universal(m, 1);
  EXPECT_EQ(r.component_states, 1u);
  EXPECT_EQ(r.component_transitions, 2u);
  EXPECT_EQ(r.in_component, (std::vector<char>{0, 1}));
  // Every transition of a strongly connected machine is inside.
  const UniversalResult all = decide_universal(machine_from_text(testing::kFourSteps), 0);
  EXPECT_EQ(all.component_transitions, machine_from_text(testing::kFourSteps).transition_count());
}

TEST(Universal, NoOddX) {
  const UniversalResult r = decide_universal(single_state({{2, 0}, {0, 1}}), 0);
  EXPECT_EQ(r.failed_step, UniversalStep::no_odd_x) << r.reason;
}

TEST(Universal, GcdOfX) {
  const UniversalResult r = decide_universal(single_state({{3, 0}, {0, 1}}), 0);
  EXPECT_EQ(r.failed_step, UniversalStep::gcd_x) << r.reason;
  EXPECT_EQ(r.x.gcd, 3);
  EXPECT_NE(r.reason.find("is 3"), std::string::npos);
}

TEST(Universal, SecondCounterParity) {
  // Every displacement has x + y even: the shear a = 1 leaves only even y - x.
  const UniversalResult r = decide_universal(single_state({{1, 1}, {1, -1}}), 0);
  EXPECT_EQ(r.failed_step, UniversalStep::no_odd_y) << r.reason;
}

TEST(Universal, SecondCounterGcd) {
  const UniversalResult r = decide_universal(single_state({{1, 0}, {0, 3}}), 0);
  EXPECT_EQ(r.failed_step, UniversalStep::gcd_y) << r.reason;
  EXPECT_EQ(r.y.gcd, 3);
}

TEST(Universal, ShearIsNeeded) {
  // (1, 5) and (0, 1): universal; the x-generator drags y along (a = 5).
  const Machine m = single_state({{1, 5}, {0, 1}, {2, 7}});
  const UniversalResult r = decide_universal(m, 0);
  ASSERT_TRUE(r.universal) << r.reason;
  UturnPaths uturn(m, {0});
  for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {-7, 3}, {123456, -654321}}) {
    const Configuration target{0, x, y};
    EXPECT_TRUE(check_witness(m, {0, 0, 0}, target, universal_witness(m, r, uturn, target)).ok);
  }
}

TEST(Universal, AgreesWithTheNineQueriesOnRandomMachines) {
  int universal = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    support::Rng rng(seed);
    RandomUturnSpec spec;
    spec.states = 4;
    spec.transitions = 5;
    spec.max_weight = 2;
    spec.obstruction = static_cast<Obstruction>(seed % 5);
    const RandomUturnMachine rm = random_uturn_machine(spec, rng);
    const UniversalResult r = decide_universal(rm.machine, 0);
    bool reference = true;
    for (int u = -1; u <= 1 && reference; ++u)
      for (int v = -1; v <= 1 && reference; ++v)
        reference = reach(ReachQuery{&rm.machine, {0, 0, 0}, {0, u, v}}).reachable;
    if (rm.obstruction == Obstruction::unreachable) reference = false;
    EXPECT_EQ(r.universal, reference) << "seed " << seed << ": " << r.reason;
    if (rm.obstruction != Obstruction::none) {
      EXPECT_FALSE(r.universal) << "seed " << seed;
    }
    if (!r.universal) continue;
    ++universal;
    UturnPaths uturn(rm.machine, rm.involution);
    const Configuration target{rm.machine.state_count() - 1, BigInt("-31415926535897932384626"), 27};
    EXPECT_TRUE(check_witness(rm.machine, {0, 0, 0}, target, universal_witness(rm.machine, r, uturn, target)).ok);
  }
  EXPECT_GT(universal, 0);
}

TEST(UniversalCli, ReasonsWitnessAndMissingUturn) {
  const std::string four = temp_file("four.json", testing::kFourSteps);
  auto r = footlab::testing::run_cli("2cm universal " + four + " --from q --witness 12345678901234567890,-3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  support::Json j = support::parse_json(r.out, "out");
  EXPECT_TRUE(j["universal"].get<bool>());
  EXPECT_TRUE(j["witness_replayed"].get<bool>());
  const std::string odd = temp_file("even.json",
      R"({"states": ["q"], "transitions": [["q",2,0,"q"],["q",-2,0,"q"],["q",0,1,"q"],["q",0,-1,"q"]]})");
  r = footlab::testing::run_cli("2cm universal " + odd + " --from q --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = support::parse_json(r.out, "out");
  EXPECT_FALSE(j["universal"].get<bool>());
  EXPECT_EQ(j["failed_step"], "no-odd-x");
  const std::string no_uturn = temp_file("nou.json", R"({"states": ["q"], "transitions": [["q",1,0,"q"],["q",0,1,"q"]]})");
  r = footlab::testing::run_cli("2cm universal " + no_uturn + " --from q --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = support::parse_json(r.out, "out");
  EXPECT_TRUE(j["universal"].is_null());
  EXPECT_NE(j["reason"].get<std::string>().find("lacks"), std::string::npos);
  r = footlab::testing::run_cli("2cm universal " + four + " --from nowhere");
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(r)) << r.err;
}

}  // namespace
}  // namespace footlab::automata
