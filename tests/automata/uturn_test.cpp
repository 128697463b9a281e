#include <gtest/gtest.h>

#include "automata/uturn.hpp"
#include "automata/uturn_random.hpp"
#include "automata/witness_check.hpp"
#include "support/error.hpp"
#include "tests/automata/uturn_helpers.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {
using testing::machine_from_text;
using testing::temp_file;

const char* kPair = R"({"states": ["a", "b"], "transitions": [["a",1,0,"a"],["b",-1,0,"b"],["a",2,1,"b"],["b",-2,-1,"a"],
  ["a",0,0,"b"],["b",0,0,"a"]]})";

TEST(Uturn, ConditionsHoldForAPairedMachine) {
  const Machine m = machine_from_text(kPair);
  const InvolutionCheck c = check_involution(m, {1, 0});
  ASSERT_TRUE(c.ok) << c.reason;
  EXPECT_EQ(m.transition(c.image[0]).from, 1u);
  const UturnReport r = check_uturn(m, Involution{1, 0});
  EXPECT_TRUE(r.uturn) << r.reason;
  ASSERT_TRUE(r.witnesses[0] && r.witnesses[1]);
  EXPECT_TRUE(check_witness(m, {0, 0, 0}, {1, 0, 0}, *r.witnesses[0]).ok);
  EXPECT_TRUE(check_witness(m, {1, 0, 0}, {0, 0, 0}, *r.witnesses[1]).ok);
}

TEST(Uturn, IdentityFailsConditionTwo) {
  const Machine m = machine_from_text(kPair);
  const InvolutionCheck c = check_involution(m, {0, 1});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.reason.find("condition 2"), std::string::npos) << c.reason;
}

TEST(Uturn, SearchFindsTheInvolution) {
  const Machine m = machine_from_text(kPair);
  const InvolutionSearch s = search_involution(m);
  ASSERT_TRUE(s.involution);
  EXPECT_EQ(*s.involution, (Involution{1, 0}));
  const UturnReport r = check_uturn(m, std::nullopt);
  EXPECT_TRUE(r.uturn && r.searched);
}

TEST(Uturn, SearchFindsInvolutionsOfRandomMachines) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    support::Rng rng(seed);
    RandomUturnSpec spec;
    spec.states = 8;
    spec.transitions = 12;
    const RandomUturnMachine rm = random_uturn_machine(spec, rng);
    ASSERT_TRUE(check_involution(rm.machine, rm.involution).ok);
    const InvolutionSearch s = search_involution(rm.machine);
    ASSERT_TRUE(s.involution) << "seed " << seed;
    EXPECT_TRUE(check_involution(rm.machine, *s.involution).ok);
  }
}

TEST(Uturn, NoInvolutionWhenDisplacementsDoNotMirror) {
  const Machine m = machine_from_text(R"({"states": ["a","b"], "transitions": [["a",1,0,"b"],["b",1,0,"a"]]})");
  EXPECT_FALSE(search_involution(m).involution);
  EXPECT_FALSE(check_uturn(m, std::nullopt).uturn);
}

TEST(Uturn, ConditionThreeFailsWithoutZeroPath) {
  // Every walk a -> b has an odd x-displacement.
  const Machine m = machine_from_text(R"({"states": ["a","b"], "transitions": [["a",1,0,"b"],["b",-1,0,"a"]]})");
  ASSERT_TRUE(check_involution(m, {1, 0}).ok);
  const UturnReport r = check_uturn(m, Involution{1, 0});
  EXPECT_FALSE(r.uturn);
  EXPECT_NE(r.reason.find("condition 3"), std::string::npos) << r.reason;
  UturnPaths paths(m, {1, 0});
  EXPECT_THROW(paths.at(0), InputError);
}

TEST(Uturn, NotAnInvolutionIsAnInputError) {
  const Machine m = machine_from_text(R"({"states": ["a","b","c"], "transitions": []})");
  const support::Json j = support::parse_json(R"({"a": "b", "b": "c", "c": "a"})", "t");
  try {
    involution_from_json(m, support::JsonField(j, "inv.json"));
    FAIL() << "accepted a 3-cycle";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inv.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not an involution"), std::string::npos);
  }
  const support::Json unknown = support::parse_json(R"({"a": "a", "b": "b", "c": "zz"})", "t");
  EXPECT_THROW(involution_from_json(m, support::JsonField(unknown, "inv.json")), InputError);
}

TEST(UturnCli, JsonAnswerAndBadInvolutionFile) {
  const std::string machine = temp_file("pair.json", kPair);
  auto r = footlab::testing::run_cli("2cm uturn " + machine + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json j = support::parse_json(r.out, "out");
  EXPECT_TRUE(j["uturn"].get<bool>());
  EXPECT_EQ(j["involution"]["a"], "b");
  const std::string bad = temp_file("inv.json", R"({"a": "a", "b": "a"})");
  r = footlab::testing::run_cli("2cm uturn " + machine + " --involution " + bad);
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(r)) << r.err;
  const std::string wrong = temp_file("inv2.json", R"({"a": "a", "b": "b"})");
  r = footlab::testing::run_cli("2cm uturn " + machine + " --involution " + wrong + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(support::parse_json(r.out, "out")["uturn"].get<bool>());
}

}  // namespace
}  // namespace footlab::automata
