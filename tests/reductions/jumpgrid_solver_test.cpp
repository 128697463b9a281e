// The bitset BFS against the queue BFS reference (§2.4).
#include <gtest/gtest.h>

#include "reductions/jumpgrid_random.hpp"
#include "reductions/jumpgrid_solve.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {
namespace {

JumpInstance empty_instance(LatticePoint s, LatticePoint g) {
  JumpInstance i;
  i.start = s, i.goal = g;
  return i;
}

TEST(JumpSolver, FreePlaneDistanceIsCeilingOfQuarterDisplacements) {
  for (std::int64_t dx = 0; dx <= 13; ++dx)
    for (std::int64_t dy = 0; dy <= 13; ++dy) {
      const JumpSolution s = solve_instance(empty_instance({0, 0}, {dx, -dy}));
      ASSERT_TRUE(s.jumps);
      EXPECT_EQ(*s.jumps, (dx + 3) / 4 + (dy + 3) / 4) << dx << "," << dy;
    }
}

TEST(JumpSolver, JumpsOverThreeBlockedPointsButNotFour) {
  // A wall x in [1, w] spanning far in y; the robot must cross it along x.
  for (std::int64_t w = 1; w <= 4; ++w) {
    JumpInstance i = empty_instance({0, 0}, {w + 1, 0});
    i.polygons = {{{1, -50}, {w, -50}, {w, 50}, {1, 50}}};
    if (w == 1) i.polygons = {{{1, -50}, {2, 50}, {1, 50}}};  // a sliver: only x = 1 on row 0
    const JumpSolution s = solve_instance(i);
    if (w <= 3) {
      ASSERT_TRUE(s.jumps);
      EXPECT_EQ(*s.jumps, 1);
    } else {
      // 4 blocked points cannot be jumped: the path goes around the wall's end.
      ASSERT_TRUE(s.jumps);
      EXPECT_GT(*s.jumps, 20);
    }
  }
}

TEST(JumpSolver, UnreachableGoal) {
  // G enclosed by a ring 4 thick (two disjoint nested polygons would touch; use 4 bars).
  JumpInstance i = empty_instance({-20, 0}, {0, 0});
  i.polygons = {{{-6, -6}, {6, -6}, {6, -3}, {-6, -3}},
                {{-6, 3}, {6, 3}, {6, 6}, {-6, 6}},
                {{-6, -2}, {-3, -2}, {-3, 2}, {-6, 2}},
                {{3, -2}, {6, -2}, {6, 2}, {3, 2}}};
  EXPECT_FALSE(solve_instance(i).jumps);
  EXPECT_FALSE(solve_instance(i, JumpSolver::queue).jumps);
}

TEST(JumpSolver, BitsetMatchesQueueOnAThousandRandomInstances) {
  support::Rng rng(2026);
  int reachable = 0;
  for (int t = 0; t < 1000; ++t) {
    RandomJumpOptions o;
    o.width = rng.between(2, 90), o.height = rng.between(2, 90);
    o.tile = rng.between(3, 9);
    o.density = rng.uniform(0.2, 1.0);
    const JumpInstance i = random_jump_instance(o, support::derive_seed(99, std::uint64_t(t)));
    const JumpSolution a = solve_instance(i, JumpSolver::bitset);
    const JumpSolution b = solve_instance(i, JumpSolver::queue);
    ASSERT_EQ(a.jumps.has_value(), b.jumps.has_value()) << "instance " << t;
    if (!a.jumps) continue;
    ++reachable;
    ASSERT_EQ(*a.jumps, *b.jumps) << "instance " << t;
    ASSERT_EQ(std::int64_t(a.path.size()) - 1, *a.jumps);
    ASSERT_EQ(std::int64_t(b.path.size()) - 1, *b.jumps);
    ASSERT_EQ(path_error(i, a.path), std::nullopt) << "instance " << t;
    ASSERT_EQ(path_error(i, b.path), std::nullopt) << "instance " << t;
  }
  EXPECT_GT(reachable, 500);
}

TEST(JumpSolver, WordBoundariesAndWideRows) {
  // Widths around multiples of 64 exercise the carries between words.
  for (std::int64_t w : {63, 64, 65, 127, 128, 129, 200}) {
    RandomJumpOptions o;
    o.width = w, o.height = 40, o.tile = 5, o.density = 0.7;
    const JumpInstance i = random_jump_instance(o, std::uint64_t(w));
    const JumpSolution a = solve_instance(i, JumpSolver::bitset), b = solve_instance(i, JumpSolver::queue);
    ASSERT_EQ(a.jumps, b.jumps) << w;
  }
}

TEST(JumpSolver, PathCheckerRejectsBadPaths) {
  JumpInstance i = empty_instance({0, 0}, {8, 0});
  i.polygons = {{{3, -1}, {5, -1}, {5, 1}, {3, 1}}};
  EXPECT_EQ(path_error(i, {{0, 0}, {2, 0}, {6, 0}, {8, 0}}), std::nullopt);
  EXPECT_NE(path_error(i, {{0, 0}, {4, 0}, {8, 0}}), std::nullopt);          // lands on the obstacle
  EXPECT_NE(path_error(i, {{0, 0}, {5, 1}, {8, 0}}), std::nullopt);          // diagonal
  EXPECT_NE(path_error(i, {{0, 0}, {2, 0}, {7, 0}, {8, 0}}), std::nullopt);  // jump of 5
  EXPECT_NE(path_error(i, {{0, 0}, {2, 0}, {6, 0}}), std::nullopt);          // does not reach G
}

}  // namespace
}  // namespace footlab::reductions
