// The bitset BFS (8 x 8 blocks, 2-bit layer codes mod 3) against the queue BFS reference
// (§2.4) where its layout can go wrong: start and goal anywhere (not only at the box's
// corners), boxes smaller than a block or not a multiple of 8, walls across block borders in y,
// and long serpentine detours whose corridors share blocks although their BFS layers are far
// apart, so the backward pass walks through many cycles of the codes mod 3.
#include <gtest/gtest.h>

#include "reductions/jumpgrid_random.hpp"
#include "reductions/jumpgrid_solve.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {
namespace {

void expect_same_as_queue(const JumpInstance& instance, const std::string& what) {
  const JumpSolution a = solve_instance(instance, JumpSolver::bitset);
  const JumpSolution b = solve_instance(instance, JumpSolver::queue);
  ASSERT_EQ(a.jumps, b.jumps) << what;
  if (!a.jumps) {
    EXPECT_EQ(a.stats.visited, b.stats.visited) << what;  // both explored S's whole component
    return;
  }
  ASSERT_EQ(std::int64_t(a.path.size()) - 1, *a.jumps) << what;
  ASSERT_EQ(path_error(instance, a.path), std::nullopt) << what;
}

LatticePoint random_free_point(const JumpInstance& instance, std::int64_t width, std::int64_t height,
                               support::Rng& rng) {
  while (true) {
    const LatticePoint p{rng.between(0, width - 1), rng.between(0, height - 1)};
    if (!is_blocked(instance, p)) return p;
  }
}

TEST(JumpBitsetBlocks, StartAndGoalAnywhereOnFiveHundredRandomInstances) {
  support::Rng rng(8);
  for (int t = 0; t < 500; ++t) {
    RandomJumpOptions o;
    o.width = rng.between(2, 70), o.height = rng.between(2, 70);
    o.tile = rng.between(3, 8);
    o.density = rng.uniform(0.3, 1.0);
    JumpInstance i = random_jump_instance(o, support::derive_seed(77, std::uint64_t(t)));
    i.start = random_free_point(i, o.width, o.height, rng);
    i.goal = random_free_point(i, o.width, o.height, rng);
    expect_same_as_queue(i, "instance " + std::to_string(t));
  }
}

TEST(JumpBitsetBlocks, TinyBoxesOfEverySizeUpToTwoBlocks) {
  // Boxes of (w + 2) x (h + 2) points: smaller than one block, exactly one, and up to two.
  for (std::int64_t w = 1; w <= 15; ++w)
    for (std::int64_t h = 1; h <= 15; ++h) {
      JumpInstance i;
      i.start = {0, 0}, i.goal = {w - 1, h - 1};
      expect_same_as_queue(i, std::to_string(w) + "x" + std::to_string(h));
      i.start = {w - 1, 0}, i.goal = {0, h - 1};
      expect_same_as_queue(i, std::to_string(w) + "x" + std::to_string(h) + " mirrored");
    }
}

TEST(JumpBitsetBlocks, JumpsOverThreeBlockedRowsButNotFourAtEveryBlockOffset) {
  // A horizontal wall of `rows` blocked rows between S and G, shifted through all 8 offsets of
  // the block grid by a small obstacle far below that moves the box's origin.
  for (std::int64_t rows = 1; rows <= 4; ++rows)
    for (std::int64_t shift = 0; shift < 8; ++shift) {
      JumpInstance i;
      i.start = {0, 0}, i.goal = {0, rows + 1};
      i.polygons = {{{-60, 1}, {60, 1}, {60, rows}, {-60, rows}},
                    {{-3, -10 - shift}, {-2, -10 - shift}, {-2, -9 - shift}}};
      if (rows == 1) i.polygons[0] = {{-60, 1}, {60, 1}, {60, 2}};  // a sliver: only y = 1 at x = 0
      const JumpSolution s = solve_instance(i);
      ASSERT_TRUE(s.jumps);
      if (rows <= 3) EXPECT_EQ(*s.jumps, 1) << rows << " " << shift;
      else EXPECT_GT(*s.jumps, 20) << rows << " " << shift;  // around the wall's end
      expect_same_as_queue(i, "rows " + std::to_string(rows) + " shift " + std::to_string(shift));
    }
}

// A serpentine: walls 4 points thick (a jump clears at most 3 blocked points) on the left and
// right, a sealed bar at the bottom and the top, and `corridors` free corridors of `height`
// rows between bars 4 rows thick that leave a `gap` of free columns alternately at the right
// and the left end. Polygons are disjoint, but neighbouring ones are one unit apart, so no
// free lattice point lies between them. S is in the bottom corridor, G in the top one.
JumpInstance serpentine(std::int64_t length, std::int64_t height, std::int64_t gap, std::int64_t corridors) {
  const std::int64_t period = height + 4, top = corridors * period;  // bar k occupies rows k * period + [0, 3]
  const std::int64_t right = length + 4;                             // the right wall is x in [right, right + 3]
  JumpInstance i;
  i.polygons.push_back({{0, 0}, {3, 0}, {3, top + 3}, {0, top + 3}});
  i.polygons.push_back({{right, 0}, {right + 3, 0}, {right + 3, top + 3}, {right, top + 3}});
  for (std::int64_t k = 0; k <= corridors; ++k) {
    const std::int64_t y = k * period;
    std::int64_t lo = 4, hi = right - 1;  // sealed on both sides
    if (k > 0 && k < corridors) (k % 2 ? hi : lo) += k % 2 ? -gap : gap;
    i.polygons.push_back({{lo, y}, {hi, y}, {hi, y + 3}, {lo, y + 3}});
  }
  i.start = {4, 4};
  i.goal = {corridors % 2 ? right - 1 : 4, top - 1};
  return i;
}

TEST(JumpBitsetBlocks, SerpentineDetoursThroughManyCodeCycles) {
  for (std::int64_t height : {1, 2, 3, 5})
    for (std::int64_t gap : {1, 2, 3})
      for (std::int64_t length : {37, 64, 90}) {
        const JumpInstance i = serpentine(length, height, gap, 9);
        const std::string what = "height " + std::to_string(height) + " gap " + std::to_string(gap) + " length " +
                                 std::to_string(length);
        const JumpSolution s = solve_instance(i);
        ASSERT_TRUE(s.jumps) << what;
        // Each corridor is crossed from one gap to the other: at least 9 * (length - 2 gap) / 4
        // jumps, tens of cycles of the codes mod 3 for the backward pass.
        EXPECT_GE(*s.jumps, 9 * (length - 2 * gap) / 4) << what;
        expect_same_as_queue(i, what);
        // Deterministic: the same path again.
        EXPECT_EQ(solve_instance(i).path, s.path) << what;
      }
}

TEST(JumpBitsetBlocks, SealedSerpentineIsUnreachable) {
  JumpInstance i = serpentine(50, 2, 2, 5);
  i.polygons[4][0].x -= 2, i.polygons[4][3].x -= 2;  // close the gap of bar 2 (at its left end)
  EXPECT_FALSE(solve_instance(i).jumps);
  EXPECT_FALSE(solve_instance(i, JumpSolver::queue).jumps);
}

TEST(JumpBitsetBlocks, StartEqualsGoal) {
  JumpInstance i;
  i.start = i.goal = {5, 5};
  i.polygons = {{{0, 0}, {2, 0}, {2, 2}}};
  const JumpSolution s = solve_instance(i);
  ASSERT_TRUE(s.jumps);
  EXPECT_EQ(*s.jumps, 0);
  EXPECT_EQ(s.path, std::vector<LatticePoint>{i.start});
}

TEST(JumpBitsetBlocks, MemoryIsTwoBitsPerPointPlusTheBitmap) {
  RandomJumpOptions o;
  o.width = o.height = 1000;
  const JumpInstance i = random_jump_instance(o, 5);
  const JumpSolution s = solve_instance(i);
  // 1002 x 1002 points: 126 x 126 blocks of 16 bytes with a ring of ghost blocks, the bitmap
  // of 16 words per row, and the front lists (well under 1 MB here).
  const std::uint64_t planes = 128 * 128 * 16, bitmap = 1002 * 16 * 8;
  EXPECT_GE(s.stats.memory_bytes, planes + bitmap);
  EXPECT_LT(s.stats.memory_bytes, planes + bitmap + (1u << 20));
}

}  // namespace
}  // namespace footlab::reductions
