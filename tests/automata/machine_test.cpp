#include <gtest/gtest.h>

#include "automata/machine.hpp"
#include "support/error.hpp"
#include "tests/automata/automata_test_util.hpp"

namespace footlab::automata {
namespace {

std::string error_of(const std::string& text) {
  try {
    test::parse_machine(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Machine, ParsesNumbersAndDecimalStringsOfAnyLength) {
  const Machine m = test::parse_machine(
      R"({"states": ["q0", "q1"], "transitions": [["q0", -3, "12", "q1"], ["q1", "123456789012345678901234567890", 0, "q0"]]})");
  ASSERT_EQ(m.state_count(), 2u);
  ASSERT_EQ(m.transition_count(), 2u);
  EXPECT_EQ(m.transition(0).dx, -3);
  EXPECT_EQ(m.transition(0).dy, 12);
  EXPECT_EQ(m.transition(1).dx, BigInt("123456789012345678901234567890"));
  EXPECT_EQ(m.transition(1).to, 0u);
}

TEST(Machine, RoundTripsThroughJson) {
  const Machine m = test::parse_machine(
      R"({"states": ["a", "b"], "transitions": [["a", "-99999999999999999999", "1", "b"]], "uturn": {"a": "b", "b": "a"}})");
  const support::Json doc = machine_to_json(m);
  const Machine back = machine_from_json(support::JsonField(doc, "x"));
  EXPECT_EQ(back.transition(0).dx, m.transition(0).dx);
  ASSERT_TRUE(back.uturn);
  EXPECT_EQ((*back.uturn)[0], 1u);
}

TEST(Machine, ErrorsNameTheJsonPath) {
  EXPECT_NE(error_of(R"({"states": ["q0"], "transitions": [["q0", 1, 2, "q9"]]})").find("m.json: transitions[0][3]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"states": ["q0"], "transitions": [["q0", 1, 2, "q9"]]})").find("unknown state"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"states": ["q0", "q0"], "transitions": []})").find("m.json: states[1]"), std::string::npos);
  EXPECT_NE(error_of(R"({"states": ["q0", "q0"], "transitions": []})").find("duplicate"), std::string::npos);
  EXPECT_NE(error_of(R"({"states": ["q0"], "transitions": [["q0", "1.5", 2, "q0"]]})").find("transitions[0][1]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"states": ["q0"], "transitions": [["q0", 1, "x", "q0"]]})").find("transitions[0][2]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"states": ["q0"], "transitions": [["q0", 1, "q0"]]})").find("transitions[0]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"states": ["q0"], "transitions": [], "extra": 1})").find("m.json: extra"), std::string::npos);
  EXPECT_NE(error_of(R"({"states": ["q0", "q1"], "transitions": [], "uturn": {"q0": "q1"}})").find("uturn"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"transitions": []})").find("m.json: states"), std::string::npos);
}

TEST(Machine, ParsesConfigurations) {
  const Machine m = test::parse_machine(R"({"states": ["q,0", "b"], "transitions": []})");
  const Configuration c = parse_configuration(m, "q,0,-5,100000000000000000000", "--from");
  EXPECT_EQ(c.state, 0u);
  EXPECT_EQ(c.x, -5);
  EXPECT_EQ(c.y, BigInt("100000000000000000000"));
  EXPECT_THROW(parse_configuration(m, "zz,1,2", "--from"), InputError);
  EXPECT_THROW(parse_configuration(m, "b,1", "--to"), InputError);
  EXPECT_THROW(parse_configuration(m, "b,1,x", "--to"), InputError);
}

}  // namespace
}  // namespace footlab::automata
