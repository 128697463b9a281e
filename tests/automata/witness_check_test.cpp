#include <gtest/gtest.h>

#include "automata/reach.hpp"
#include "automata/witness_check.hpp"
#include "support/error.hpp"
#include "tests/automata/automata_test_util.hpp"

namespace footlab::automata {
namespace {

// A loop machine: q0 -(1,0)-> q1 -(0,1)-> q0, q1 -(5,5)-> q2.
Machine loops() {
  return test::parse_machine(R"({"states": ["q0", "q1", "q2"], "transitions": [
      ["q0", 1, 0, "q1"], ["q1", 0, 1, "q0"], ["q1", 5, 5, "q2"]]})");
}

TEST(WitnessCheck, AcceptsACompressedWitnessWithHugeCounts) {
  const Machine m = loops();
  Witness w{{0, 2}, {{0, {0, 1}, BigInt("1000000000000000000000")}}};
  const Configuration s{0, 0, 0}, t{2, BigInt("1000000000000000000006"), BigInt("1000000000000000000005")};
  EXPECT_TRUE(check_witness(m, s, t, w).ok) << check_witness(m, s, t, w).failure;
  EXPECT_EQ(w.expanded_length(), BigInt("2000000000000000000002"));
}

TEST(WitnessCheck, RejectsTamperedWitnesses) {
  const Machine m = loops();
  const Configuration s{0, 0, 0}, t{2, 9, 8};
  const Witness good{{0, 2}, {{0, {0, 1}, 3}}};
  ASSERT_TRUE(check_witness(m, s, t, good).ok);

  Witness wrong_count = good;
  wrong_count.cycles[0].repetitions = 4;
  EXPECT_FALSE(check_witness(m, s, t, wrong_count).ok);

  Witness missing = good;
  missing.walk.erase(missing.walk.begin());
  EXPECT_FALSE(check_witness(m, s, t, missing).ok);

  Witness wrong_order = good;
  std::swap(wrong_order.cycles[0].cycle[0], wrong_order.cycles[0].cycle[1]);
  EXPECT_FALSE(check_witness(m, s, t, wrong_order).ok);

  Witness no_such = good;
  no_such.walk[1] = 17;
  EXPECT_FALSE(check_witness(m, s, t, no_such).ok);

  Witness open_cycle = good;
  open_cycle.cycles[0].cycle = {0};
  EXPECT_FALSE(check_witness(m, s, t, open_cycle).ok);

  Witness misplaced = good;  // position 1 is q1: the cycle starts at q0
  misplaced.cycles[0].position = 1;
  EXPECT_FALSE(check_witness(m, s, t, misplaced).ok);

  Witness zero = good;
  zero.cycles[0].repetitions = 0;
  EXPECT_FALSE(check_witness(m, s, t, zero).ok);

  EXPECT_FALSE(check_witness(m, Configuration{1, 0, 0}, t, good).ok);  // wrong source state
}

TEST(WitnessCheck, JsonRoundTripAndTransitionsNotInTheMachine) {
  const Machine m = loops();
  const Witness good{{0, 2}, {{0, {0, 1}, 3}}};
  const support::Json doc = witness_to_json(m, good);
  const Witness back = witness_from_json(m, support::JsonField(doc, "w.json"));
  EXPECT_TRUE(check_witness(m, Configuration{0, 0, 0}, Configuration{2, 9, 8}, back).ok);
  support::Json bad = doc;
  bad["walk"][1][1] = "6";
  try {
    witness_from_json(m, support::JsonField(bad, "w.json"));
    FAIL() << "accepted a transition that is not in the machine";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("w.json: walk[1]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace footlab::automata
