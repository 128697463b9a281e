// 3-SAT -> jump grid end to end: generate -> validate -> solve -> decode (App. D).
#include <gtest/gtest.h>

#include "reductions/jumpgrid_3sat.hpp"
#include "reductions/jumpgrid_solve.hpp"
#include "reductions/sat3_family.hpp"
#include "support/error.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {
namespace {

void check_end_to_end(const Cnf3& f) {
  const JumpInstance i = reduce_3sat_to_jumpgrid(f);
  // Round trip through JSON re-validates every polygon and disjointness exactly.
  const JumpInstance back = parse_jump_instance(jump_instance_to_json(i), "generated");
  ASSERT_EQ(back.polygons.size(), expected_polygon_count(f));
  ASSERT_EQ(vertex_count(back), expected_vertex_count(f));
  const JumpSolution s = solve_instance(back);
  ASSERT_TRUE(s.jumps);
  ASSERT_EQ(path_error(back, s.path), std::nullopt);
  ASSERT_GE(*s.jumps, *back.ref);
  const bool sat = solve_with_cadical(f).has_value();
  ASSERT_EQ(sat, *s.jumps == *back.ref) << to_dimacs(f);
  const auto decoded = decode_path(back, f, s.path);
  if (sat) {
    ASSERT_TRUE(decoded);
    EXPECT_TRUE(decoded->satisfies) << to_dimacs(f);
  } else {
    EXPECT_FALSE(decoded);
  }
  EXPECT_EQ(solve_instance(back, JumpSolver::queue).jumps, s.jumps);
}

TEST(Jumpgrid3Sat, TinyFormulasEndToEnd) {
  check_end_to_end(parse_dimacs_3cnf("p cnf 3 1\n1 2 3 0\n", "f"));
  check_end_to_end(parse_dimacs_3cnf("p cnf 3 2\n1 2 3 0\n-1 -2 -3 0\n", "f"));
  check_end_to_end(all_sign_patterns());
  for (const auto& f : three_variable_formulas_up_to_symmetry(3)) check_end_to_end(f);
}

TEST(Jumpgrid3Sat, SevenPatternsHaveExactlyOneSolution) {
  Cnf3 f = all_sign_patterns();
  // Group g falsifies exactly the clause whose sign pattern is g; without pattern 5, only
  // group 5 (v1 = v3 = 1, v2 = 0) satisfies every clause.
  f.clauses.erase(f.clauses.begin() + 5);
  const JumpInstance i = reduce_3sat_to_jumpgrid(f);
  const JumpSolution s = solve_instance(i);
  ASSERT_EQ(s.jumps, i.ref);
  const auto decoded = decode_path(i, f, s.path);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->group, 5u);
  EXPECT_TRUE(decoded->satisfies);
}

TEST(Jumpgrid3Sat, RandomFormulasEndToEnd) {
  support::Rng rng(5);
  for (int t = 0; t < 60; ++t) {
    const int k = int(rng.between(3, 6)), K = int(rng.between(1, 6 * k));
    check_end_to_end(random_3cnf(k, K, rng.next()));
  }
}

TEST(Jumpgrid3Sat, PolygonCountFormula) {
  for (int k = 3; k <= 10; ++k)
    for (int K : {1, 5, 17}) {
      const Cnf3 f = random_3cnf(k, K, std::uint64_t(k * 100 + K));
      const JumpInstance i = reduce_3sat_to_jumpgrid(f);
      const std::uint64_t lanes = std::uint64_t{1} << k;
      EXPECT_EQ(i.polygons.size(), lanes - 1 + std::uint64_t(K) * (lanes / 8));
      EXPECT_EQ(vertex_count(i), 4 * i.polygons.size());
    }
}

TEST(Jumpgrid3Sat, DecodingRejectsLongerPaths) {
  const Cnf3 f = all_sign_patterns();
  const JumpInstance i = reduce_3sat_to_jumpgrid(f);
  const JumpSolution s = solve_instance(i);
  ASSERT_TRUE(s.jumps);
  EXPECT_GT(*s.jumps, *i.ref);
  EXPECT_FALSE(decode_path(i, f, s.path));
}

TEST(Jumpgrid3Sat, TooManyVariablesRefused) {
  Cnf3 f = random_3cnf(kMaxLaneVariables + 1, 3, 1);
  EXPECT_THROW(reduce_3sat_to_jumpgrid(f), InputError);
}

}  // namespace
}  // namespace footlab::reductions
