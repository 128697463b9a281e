// Witnesses stay compressed end to end: U-turn paths, the closed walks of App. A and the
// universal witnesses built from them (automata/witness.hpp: append, involute, repeat).
#include <gtest/gtest.h>

#include "automata/universal.hpp"
#include "automata/uturn.hpp"
#include "automata/uturn_random.hpp"
#include "automata/witness_check.hpp"
#include "support/error.hpp"
#include "support/rng.hpp"
#include "tests/automata/automata_test_util.hpp"
#include "tests/automata/uturn_helpers.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {
using testing::machine_from_text;
using testing::temp_file;

// a^T = b. Every walk a -> b crosses a -> b once more than b -> a, so its x-displacement is
// -10^10 plus (loops at a) - (loops at b): a U-turn path a ->*_(0,0) b has at least 10^10 + 1
// transitions. The y-loops make the machine universal from a (steps 1-4 of App. A pass).
const char* kLongUturn = R"({"states": ["a", "b"], "transitions": [
  ["a", 1, 0, "a"], ["b", -1, 0, "b"], ["a", "-10000000000", 0, "b"], ["b", "10000000000", 0, "a"],
  ["a", 0, 1, "a"], ["b", 0, -1, "b"]], "uturn": {"a": "b", "b": "a"}})";

BigInt displacement_x(const Machine& m, const std::vector<TransitionId>& walk) {
  BigInt x = 0;
  for (TransitionId t : walk) x += m.transition(t).dx;
  return x;
}

TEST(CompressedWitness, RepeatIsAReorderingOfTheCopies) {
  // q --(1,0)--> r --(0,1)--> q, with a loop (2,0) at r: closed at q.
  const Machine m = machine_from_text(
      R"({"states": ["q", "r"], "transitions": [["q",1,0,"r"],["r",0,1,"q"],["r",2,0,"r"]]})");
  const Witness closed{{0, 1}, {CycleInsertion{1, {2}, 3}}};
  ASSERT_TRUE(check_witness(m, {0, 0, 0}, {0, 7, 1}, closed).ok);
  const Witness five = repeat(closed, 5);
  EXPECT_TRUE(check_witness(m, {0, 0, 0}, {0, 35, 5}, five).ok);
  EXPECT_EQ(five.expanded_length(), 5 * closed.expanded_length());
  const auto walk = test::expand(five);
  EXPECT_EQ(walk.size(), 5 * test::expand(closed).size());
  EXPECT_EQ(displacement_x(m, walk), 35);
  EXPECT_EQ(repeat(closed, 1).cycles.size(), closed.cycles.size());
}

TEST(CompressedWitness, AppendShiftsTheCyclesOfTheSecond) {
  const Machine m = machine_from_text(
      R"({"states": ["q", "r"], "transitions": [["q",1,0,"r"],["r",0,1,"q"],["r",2,0,"r"]]})");
  Witness w{{0}, {CycleInsertion{1, {2}, 4}}};         // q -> r, then the loop 4 times
  append(w, Witness{{1, 0}, {CycleInsertion{2, {2}, 2}}});  // r -> q -> r, then the loop twice
  EXPECT_TRUE(check_witness(m, {0, 0, 0}, {1, 14, 1}, w).ok);
  EXPECT_EQ(w.cycles.back().position, 3u);
  EXPECT_EQ(expand(w, 100, "w").size(), 9u);
  EXPECT_THROW(expand(w, 8, "w"), InputError);
}

TEST(CompressedWitness, UturnPathOfTenBillionTransitionsStaysSmall) {
  const Machine m = machine_from_text(kLongUturn);
  UturnPaths paths(m, *m.uturn);
  const Witness& u = paths.at(0);
  EXPECT_GT(u.expanded_length(), BigInt(1'000'000'000));
  EXPECT_TRUE(check_witness(m, {0, 0, 0}, {1, 0, 0}, u).ok);
  // The image under the involution is the U-turn path of b, without a second query.
  const Witness& back = paths.at(1);
  EXPECT_EQ(paths.queries(), 1u);
  EXPECT_TRUE(check_witness(m, {1, 0, 0}, {0, 0, 0}, back).ok);
  EXPECT_LT(witness_to_json(m, u).dump().size(), 2000u);
  EXPECT_THROW(paths.explicit_at(0), InputError);  // expansion only within a limit
}

TEST(CompressedWitness, UniversalWitnessThroughALongUturnIsAFewKilobytes) {
  const Machine m = machine_from_text(kLongUturn);
  const UniversalResult r = decide_universal(m, 0);
  ASSERT_TRUE(r.universal) << r.reason;
  UturnPaths paths(m, *m.uturn);
  // Negative counts need U(a) C^T U(b): both U-turn paths appear in the witness.
  const BigInt big("-115792089237316195423570985008687907853269984665640564039457584007913129639935");
  for (const Configuration& target : {Configuration{0, big, big}, Configuration{1, -big, big}, Configuration{1, 5, -3}}) {
    const Witness w = universal_witness(m, r, paths, target);
    EXPECT_TRUE(check_witness(m, {0, 0, 0}, target, w).ok);
    EXPECT_GT(w.expanded_length(), BigInt(1'000'000'000));
    const std::size_t bytes = witness_to_json(m, w).dump().size();
    EXPECT_LT(bytes, 8000u) << "witness JSON of " << bytes << " bytes";
    Witness tampered = w;
    tampered.cycles.back().repetitions += 1;
    EXPECT_FALSE(check_witness(m, {0, 0, 0}, target, tampered).ok);
  }
}

// Item 442 of thm-2.2.2 at the default seed (20130701, full scale): its U-turn path of q2 has
// 5,449,074 transitions, and both its witnesses failed while U-turn paths were expanded.
TEST(CompressedWitness, Thm222FullScaleItem442Replays) {
  const UniversalTrial trial = universal_trial(support::derive_seed(20130701, 442));
  const Machine& m = trial.random.machine;
  const UniversalResult r = decide_universal(m, 0);
  ASSERT_TRUE(r.universal) << r.reason;
  UturnPaths paths(m, trial.random.involution);
  EXPECT_EQ(paths.at(*m.find_state("q2")).expanded_length(), BigInt(5'449'074));
  for (const Configuration& target : trial.targets) {
    const Witness w = universal_witness(m, r, paths, target);
    EXPECT_TRUE(check_witness(m, {0, 0, 0}, target, w).ok);
    EXPECT_LT(witness_to_json(m, w).dump().size(), 40000u);
  }
}

TEST(CompressedWitnessCli, UniversalWitnessAndExplicitOnRequest) {
  const std::string machine = temp_file("long-uturn.json", kLongUturn);
  auto r = footlab::testing::run_cli("2cm universal " + machine + " --from a --witness b,-3,12 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::parse_json(r.out, "out");
  EXPECT_TRUE(doc["universal"].get<bool>());
  EXPECT_GT(BigInt(doc["witness_expanded_length"].get<std::string>()), BigInt(1'000'000'000));
  const std::string witness = temp_file("w.json", doc["witness"].dump());
  r = footlab::testing::run_cli("2cm check " + machine + " --from a,0,0 --to b,-3,12 --witness " + witness + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(support::parse_json(r.out, "out")["valid"].get<bool>());
  // Expanding 10^10 transitions is refused, in one line, with nothing printed.
  r = footlab::testing::run_cli("2cm universal " + machine + " --from a --witness=-1,1 --explicit");
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find("--explicit-limit"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  // A small machine: the expanded walk has the announced length.
  const std::string four = temp_file("four.json", testing::kFourSteps);
  r = footlab::testing::run_cli("2cm universal " + four + " --from q --witness 7,-5 --explicit --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json small = support::parse_json(r.out, "out");
  EXPECT_EQ(std::to_string(small["explicit_walk"].size()), small["witness_expanded_length"].get<std::string>());
}

}  // namespace
}  // namespace footlab::automata
