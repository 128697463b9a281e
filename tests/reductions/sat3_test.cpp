// DIMACS 3-CNF input, CaDiCaL against enumeration, and the 3-variable family (App. D).
#include <gtest/gtest.h>

#include "reductions/sat3_family.hpp"
#include "support/error.hpp"

namespace footlab::reductions {
namespace {

TEST(Sat3, ParsesDimacs) {
  const Cnf3 f = parse_dimacs_3cnf("c a comment\np cnf 4 2\n1 -2 3 0\n-4 2\n 1 0\n", "f.cnf");
  EXPECT_EQ(f.variables, 4);
  ASSERT_EQ(f.clauses.size(), 2u);
  EXPECT_EQ(f.clauses[1], (std::array<int, 3>{-4, 2, 1}));
}

TEST(Sat3, MalformedDimacsRejectedWithTheLine) {
  const std::vector<std::string> bad = {
      "1 2 3 0\n",                    // no header
      "p cnf 3 1\n1 2 0\n",           // 2 literals
      "p cnf 3 1\n1 2 3 -1 0\n",      // 4 literals
      "p cnf 3 1\n1 -1 2 0\n",        // repeated variable
      "p cnf 3 1\n1 2 4 0\n",         // variable out of range
      "p cnf 3 2\n1 2 3 0\n",         // clause count mismatch
      "p cnf 3 1\n1 2 x 0\n",         // not an integer
      "p cnf 3 1\n1 2 3\n",           // unterminated
      "p dnf 3 1\n1 2 3 0\n",         // wrong kind
  };
  for (const auto& text : bad) EXPECT_THROW(parse_dimacs_3cnf(text, "bad.cnf"), InputError) << text;
  try {
    parse_dimacs_3cnf("p cnf 3 1\n1 2 0\n", "bad.cnf");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.cnf: line 2"), std::string::npos);
  }
}

TEST(Sat3, CadicalAgreesWithEnumeration) {
  int sat = 0, unsat = 0;
  for (int t = 0; t < 300; ++t) {
    const int k = 3 + t % 5;
    const Cnf3 f = random_3cnf(k, 2 + t % 25, std::uint64_t(t));
    const auto a = solve_with_cadical(f), b = solve_by_enumeration(f);
    ASSERT_EQ(a.has_value(), b.has_value()) << to_dimacs(f);
    if (a) {
      EXPECT_TRUE(satisfies(f, *a));
    }
    (a ? sat : unsat) += 1;
  }
  EXPECT_GT(sat, 20);
  EXPECT_GT(unsat, 20);
}

TEST(Sat3, AllSignPatternsUnsatisfiable) {
  EXPECT_FALSE(solve_with_cadical(all_sign_patterns()));
  EXPECT_FALSE(solve_by_enumeration(all_sign_patterns()));
}

TEST(Sat3, ThreeVariableFamilyUpToSymmetry) {
  // Orbits of k-subsets of the cube's 8 vertices under its 48 symmetries: 1, 3, 3 for k = 1, 2, 3
  // (for k = 2: edge, face diagonal, long diagonal; for k = 3: a path, a bent triple, the triangle).
  const auto f = three_variable_formulas_up_to_symmetry(3);
  std::array<int, 4> by_size{};
  for (const auto& x : f) by_size[x.clauses.size()] += 1;
  EXPECT_EQ(by_size[1], 1);
  EXPECT_EQ(by_size[2], 3);
  EXPECT_EQ(by_size[3], 3);
  for (const auto& x : f) EXPECT_TRUE(solve_by_enumeration(x).has_value());  // <= 3 clauses: satisfiable
}

TEST(Sat3, GroupNumbersEncodeAssignmentsInBinary) {
  const Assignment a = assignment_of_group(4, 0b1010);
  EXPECT_EQ(a, (Assignment{false, true, false, true}));
  EXPECT_EQ(group_of_assignment(a), 0b1010u);
}

}  // namespace
}  // namespace footlab::reductions
