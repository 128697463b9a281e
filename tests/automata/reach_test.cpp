#include <gtest/gtest.h>

#include "automata/random_machine.hpp"
#include "automata/reach.hpp"
#include "automata/witness_check.hpp"
#include "tests/automata/automata_test_util.hpp"
#include "support/text.hpp"

namespace footlab::automata {
namespace {

ReachResult decide(const Machine& m, Configuration s, Configuration t, Engine engine = Engine::smt,
                   std::int64_t box = 60) {
  ReachQuery q{&m, s, t};
  q.engine = engine;
  q.box = box;
  return reach(q);
}

void expect_both(const Machine& m, Configuration s, Configuration t, bool reachable) {
  EXPECT_EQ(decide(m, s, t).reachable, reachable) << "smt";
  EXPECT_EQ(decide(m, s, t, Engine::bfs).reachable, reachable) << "bfs";
}

TEST(Reach, UnreachableByParity) {
  const Machine m = test::parse_machine(R"({"states": ["q"], "transitions": [["q", 2, 0, "q"], ["q", -2, 0, "q"]]})");
  expect_both(m, {0, 0, 0}, {0, 1, 0}, false);
  expect_both(m, {0, 0, 0}, {0, 8, 0}, true);
}

TEST(Reach, UnreachableStateNotConnected) {
  const Machine m = test::parse_machine(R"({"states": ["a", "b"], "transitions": [["a", 1, 0, "a"], ["b", 0, 0, "b"]]})");
  expect_both(m, {0, 0, 0}, {1, 0, 0}, false);
}

TEST(Reach, UnreachableCycleThatCannotBeEntered) {
  // The loop at c would balance the flow, but c is never reachable from a: a connectivity cut.
  const Machine m = test::parse_machine(
      R"({"states": ["a", "b", "c"], "transitions": [["a", 0, 0, "b"], ["c", 0, 1, "c"], ["c", 0, 0, "b"]]})");
  const ReachResult r = decide(m, {0, 0, 0}, {1, 0, 5});
  EXPECT_FALSE(r.reachable);
  EXPECT_EQ(r.stats.method, "z3");
  EXPECT_GE(r.stats.cuts, 1u);
  expect_both(m, {0, 0, 0}, {1, 0, 0}, true);
  expect_both(m, {0, 0, 0}, {1, 0, 5}, false);
}

TEST(Reach, UnreachableByGcd) {
  const Machine m = test::parse_machine(
      R"({"states": ["q"], "transitions": [["q", 9, 0, "q"], ["q", -6, 0, "q"], ["q", 0, 1, "q"], ["q", 0, -1, "q"]]})");
  expect_both(m, {0, 0, 0}, {0, 4, 7}, false);
  expect_both(m, {0, 0, 0}, {0, 3, -7}, true);
}

TEST(Reach, UnreachableCycleOnlyAfterLeavingTheTarget) {
  // The loop at c is reachable only through b -> c, and c never returns to b.
  const Machine m = test::parse_machine(
      R"({"states": ["a", "b", "c"], "transitions": [["a", 0, 0, "b"], ["b", 0, 0, "c"], ["c", 1, 0, "c"]]})");
  expect_both(m, {0, 0, 0}, {1, 3, 0}, false);
  expect_both(m, {0, 0, 0}, {2, 3, 0}, true);
}

TEST(Reach, EmptyPathReachesTheSourceItself) {
  const Machine m = test::parse_machine(R"({"states": ["a"], "transitions": []})");
  expect_both(m, {0, 4, 4}, {0, 4, 4}, true);
  expect_both(m, {0, 4, 4}, {0, 4, 5}, false);
}

TEST(Reach, HugeCountsStayCompressed) {
  const Machine m = test::parse_machine(R"({"states": ["q", "r"], "transitions": [["q", 1, 0, "q"], ["q", 0, 7, "r"]]})");
  const BigInt far("100000000000000000000000000000000000000000000000000");
  const ReachResult r = decide(m, {0, 0, 0}, {1, far, 7});
  ASSERT_TRUE(r.reachable);
  EXPECT_EQ(r.stats.method, "z3");
  EXPECT_EQ(r.witness->expanded_length(), far + 1);
  EXPECT_LE(r.witness->walk.size() + r.witness->cycles.size(), 3u);
}

TEST(Reach, LatticeShortcutGivesCheckedCertificates) {
  // Strongly connected, closed walks spanning the plane, x - r_q invariant mod 5.
  support::Rng rng(3);
  const RandomMachine rm = random_machine(RandomMachineSpec{30, 120, BigInt(1) << 64, 5}, rng);
  const Configuration s{0, 0, 0};
  const Configuration near = random_walk_end(rm.machine, s, 200, rng);
  const ReachResult yes = decide(rm.machine, s, near);
  EXPECT_TRUE(yes.reachable);
  EXPECT_EQ(yes.stats.method, "lattice");
  const Configuration t = unreachable_target(rm, s, near, rng);
  const ReachResult no = decide(rm.machine, s, t);
  EXPECT_FALSE(no.reachable);
  ASSERT_TRUE(no.certificate);
  EXPECT_EQ(no.certificate->modulus % 5, 0);
  EXPECT_TRUE(check_unreachability(rm.machine, s, t, *no.certificate).ok);
  // The same certificate does not prove a reachable target unreachable.
  EXPECT_FALSE(check_unreachability(rm.machine, s, near, *no.certificate).ok);
}

// A random small machine: not necessarily connected, weights in [-3, 3].
Machine small_machine(support::Rng& rng) {
  Machine m;
  const size_t n = 1 + rng.below(4);
  for (size_t q = 0; q < n; ++q) m.add_state(support::numbered("q", q));
  const size_t k = 1 + rng.below(6);
  for (size_t t = 0; t < k; ++t)
    m.add_transition(rng.below(n), rng.between(-3, 3), rng.between(-3, 3), rng.below(n));
  return m;
}

// Largest |coordinate| along the expanded witness path.
BigInt excursion(const Machine& m, const Configuration& s, const Witness& w) {
  BigInt x = s.x, y = s.y, most = 0;
  for (TransitionId t : test::expand(w)) {
    x += m.transition(t).dx;
    y += m.transition(t).dy;
    most = std::max({most, BigInt(abs(x - s.x)), BigInt(abs(y - s.y))});
  }
  return most;
}

TEST(Reach, SmtAndBfsAgreeOnRandomSmallMachines) {
  const std::int64_t box = 40;
  int reachable = 0, unreachable = 0, compared = 0;
  for (std::uint64_t i = 0; i < 600; ++i) {
    support::Rng rng(support::derive_seed(2026, i));
    const Machine m = small_machine(rng);
    const Configuration s{rng.below(m.state_count()), 0, 0};
    const Configuration t{rng.below(m.state_count()), rng.between(-6, 6), rng.between(-6, 6)};
    const ReachResult smt = decide(m, s, t);
    const ReachResult bfs = decide(m, s, t, Engine::bfs, box);
    if (bfs.reachable) {
      EXPECT_TRUE(smt.reachable) << "instance " << i;  // bfs paths are real paths
    }
    if (smt.reachable) {
      // Exact comparison when the smt witness stays inside the box (bfs then must find a path).
      if (excursion(m, s, *smt.witness) <= box) {
        EXPECT_TRUE(bfs.reachable) << "instance " << i;
        ++compared;
      }
      ++reachable;
    } else {
      EXPECT_FALSE(bfs.reachable) << "instance " << i;
      ++unreachable;
      ++compared;
    }
  }
  EXPECT_GE(reachable, 100);
  EXPECT_GE(unreachable, 100);
  EXPECT_GE(compared, 500);
}

}  // namespace
}  // namespace footlab::automata
