// Guard formulas are parsed, evaluated and freed recursively, so their size is bounded: a formula
// too long or nested too deep is bad input (one line, exit 2), not a stack overflow.
#include <gtest/gtest.h>

#include <string>

#include "automata/guarded.hpp"
#include "support/error.hpp"

using namespace footlab;
using namespace footlab::automata;

TEST(GuardLimits, DeepNestingIsRefused) {
  EXPECT_NO_THROW(parse_guard_formula(std::string(64, '!') + "x=0", "f"));
  EXPECT_THROW(parse_guard_formula(std::string(65, '!') + "x=0", "f"), InputError);
  EXPECT_THROW(parse_guard_formula(std::string(100000, '(') + "x=0" + std::string(100000, ')'), "f"), InputError);
}

TEST(GuardLimits, LongFormulasAreRefusedAndLongestChainsEvaluate) {
  std::string chain = "x=0";
  while (chain.size() + 6 <= 4096) chain += " & y=0";
  const GuardFormula f = parse_guard_formula(chain, "f");
  EXPECT_TRUE(f.holds(0, 0));
  EXPECT_FALSE(f.holds(0, 1));
  EXPECT_THROW(parse_guard_formula(chain + " & x=0", "f"), InputError);
}
