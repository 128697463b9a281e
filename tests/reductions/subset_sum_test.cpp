#include <gtest/gtest.h>

#include "automata/reach.hpp"
#include "reductions/subset_sum.hpp"
#include "reductions/subset_sum_random.hpp"
#include "reductions/subset_sum_solver.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {
namespace {

bool brute_force(const SubsetSumInstance& in) {
  const size_t p = in.items.size();
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << p); ++mask) {
    BigInt s = 0;
    for (size_t i = 0; i < p; ++i)
      if ((mask >> i) & 1) s += in.items[i];
    if (s == in.target) return true;
  }
  return false;
}

TEST(SubsetSum, MachineOfFigure25) {
  const SubsetSumReduction r = reduce_subset_sum({{3, 5, 9}, 14});
  EXPECT_EQ(r.machine.state_count(), 4u);
  EXPECT_EQ(r.machine.transition_count(), 6u);
  for (const auto& t : r.machine.transitions()) EXPECT_EQ(t.dy, 0);  // one counter
  EXPECT_EQ(r.target.state, 3u);
  EXPECT_EQ(r.target.x, 14);
}

TEST(SubsetSum, SolversAgreeWithBruteForce) {
  for (std::uint64_t i = 0; i < 300; ++i) {
    support::Rng rng(support::derive_seed(11, i));
    SubsetSumInstance in;
    const size_t p = rng.below(9);
    for (size_t k = 0; k < p; ++k) in.items.push_back(rng.between(-20, 40));
    in.target = rng.between(-30, 120);
    const bool truth = brute_force(in);
    const SubsetSumAnswer mitm = solve_subset_sum(in, SubsetSumSolverLimits{0, 36});
    EXPECT_EQ(mitm.yes, truth) << i;
    if (mitm.yes) {
      EXPECT_EQ(subset_total(in, mitm.chosen), in.target);
    }
    const SubsetSumAnswer dflt = solve_subset_sum(in);
    EXPECT_EQ(dflt.yes, truth) << i;
    if (dflt.yes) {
      EXPECT_EQ(subset_total(in, dflt.chosen), in.target);
    }
    automata::ReachQuery q;
    const SubsetSumReduction red = reduce_subset_sum(in);
    q = automata::ReachQuery{&red.machine, red.source, red.target};
    const automata::ReachResult r = automata::reach(q);
    EXPECT_EQ(r.reachable, truth) << i;
    if (r.witness) {
      const auto chosen = decode_subset(in, *r.witness);
      ASSERT_TRUE(chosen);
      EXPECT_EQ(subset_total(in, *chosen), in.target);
    }
  }
}

TEST(SubsetSum, GcdCertificateAndRandomFamily) {
  const SubsetSumAnswer a = solve_subset_sum({{BigInt(1) << 200, BigInt(3) << 200}, BigInt(1)});
  EXPECT_FALSE(a.yes);
  EXPECT_EQ(a.method, "gcd");
  int yes = 0, no = 0;
  for (size_t i = 0; i < 36; ++i) {
    const RandomSubsetSum g = random_subset_sum(5, i);
    const SubsetSumAnswer ans = solve_subset_sum(g.instance);
    (ans.yes ? yes : no) += 1;
    if (g.kind == "planted") {
      EXPECT_TRUE(ans.yes);
    }
    if (g.kind == "gcd-no") {
      EXPECT_FALSE(ans.yes);
    }
  }
  EXPECT_GT(yes, 5);
  EXPECT_GT(no, 5);
}

TEST(SubsetSum, DecodeRejectsForeignWitnesses) {
  const SubsetSumInstance in{{3, 5}, 8};
  EXPECT_FALSE(decode_subset(in, automata::Witness{{0}, {}}));
  EXPECT_FALSE(decode_subset(in, automata::Witness{{0, 0}, {}}));
  const auto ok = decode_subset(in, automata::Witness{{0, 2}, {}});
  ASSERT_TRUE(ok);
  EXPECT_EQ(subset_total(in, *ok), 8);
}

}  // namespace
}  // namespace footlab::reductions
