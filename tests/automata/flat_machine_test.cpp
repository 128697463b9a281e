// The flat layout of automata/flat_machine.hpp against a reference built by a stable sort of
// the transition ids, on machines that take the one-window path and the two-level path; and
// conditions 1-2 checked on it (pairwise direct scans) against the hash index of uturn.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "automata/flat_machine.hpp"
#include "automata/uturn.hpp"
#include "automata/uturn_random.hpp"

namespace footlab::automata {
namespace {

// The edges of each state in transition order, by a stable sort of the ids on `key`.
std::vector<TransitionId> sorted_ids(const Machine& m, bool by_target) {
  std::vector<TransitionId> ids(m.transition_count());
  std::iota(ids.begin(), ids.end(), TransitionId{0});
  std::stable_sort(ids.begin(), ids.end(), [&](TransitionId a, TransitionId b) {
    return by_target ? m.transition(a).to < m.transition(b).to : m.transition(a).from < m.transition(b).from;
  });
  return ids;
}

void expect_layout(const Machine& m, const FlatMachine& f) {
  ASSERT_EQ(f.states, m.state_count());
  ASSERT_EQ(f.edges(), m.transition_count());
  const std::vector<TransitionId> out = sorted_ids(m, false), in = sorted_ids(m, true);
  bool small = true;
  for (const Transition& t : m.transitions())
    small = small && abs(t.dx) < BigInt(1) << 62 && abs(t.dy) < BigInt(1) << 62;
  EXPECT_EQ(f.small, small);
  for (std::uint32_t e = 0; e < f.edges(); ++e) {
    const Transition& t = m.transition(out[e]);
    ASSERT_EQ(f.id[e], out[e]) << "edge " << e;
    ASSERT_EQ(f.from(e), t.from);
    ASSERT_EQ(f.target(e), t.to);
    ASSERT_EQ(f.parity(e), (mpz_odd_p(t.dx.get_mpz_t()) ? 1u : 0u) | (mpz_odd_p(t.dy.get_mpz_t()) ? 2u : 0u));
    ASSERT_EQ(f.weight_x(e), t.dx);
    ASSERT_EQ(f.weight_y(e), t.dy);
    ASSERT_EQ(f.in_from[e], m.transition(in[e]).from);
  }
  // The first edge of q: the number of transitions from (into) states below q.
  std::vector<std::size_t> out_count(m.state_count() + 1, 0), in_count(m.state_count() + 1, 0);
  for (const Transition& t : m.transitions()) ++out_count[t.from + 1], ++in_count[t.to + 1];
  std::partial_sum(out_count.begin(), out_count.end(), out_count.begin());
  std::partial_sum(in_count.begin(), in_count.end(), in_count.begin());
  for (StateId q = 0; q <= m.state_count(); ++q) {
    ASSERT_EQ(f.out_begin[q], out_count[q]) << "state " << q;
    ASSERT_EQ(f.in_begin[q], in_count[q]) << "state " << q;
  }
}

RandomUturnMachine random_machine(std::size_t states, std::size_t transitions, std::int64_t max_weight,
                                  std::uint64_t seed) {
  support::Rng rng(seed);
  RandomUturnSpec spec;
  spec.states = states;
  spec.transitions = transitions;
  spec.max_weight = max_weight;
  return random_uturn_machine(spec, rng);
}

TEST(FlatMachine, OneWindowLayoutIsTheStableSortBySource) {
  const RandomUturnMachine rm = random_machine(40, 300, 5, 1);
  expect_layout(rm.machine, FlatMachine(rm.machine));
}

TEST(FlatMachine, TwoLevelLayoutIsTheStableSortBySource) {
  // About 40k edges over 3000 states: several windows of states.
  const RandomUturnMachine rm = random_machine(3000, 20000, 1'000'000, 2);
  ASSERT_GT(rm.machine.transition_count(), 30000u);
  expect_layout(rm.machine, FlatMachine(rm.machine));
}

TEST(FlatMachine, SkewedDegreesAndIsolatedStates) {
  // One state holds most edges, most states have none: windows of very different sizes.
  Machine m;
  for (int i = 0; i < 5000; ++i) {
    std::string name = "q";
    name += std::to_string(i);
    m.add_state(name);
  }
  for (int i = 0; i < 30000; ++i) m.add_transition(i % 7 == 0 ? 4999 : 17, i % 11 - 5, i % 3, (i * 7919) % 5000);
  for (int i = 0; i < 5000; i += 97) m.add_transition(i, -i, i, 0);
  expect_layout(m, FlatMachine(m));
}

TEST(FlatMachine, BigWeightsKeepTheMachineAsTheirStore) {
  RandomUturnMachine rm = random_machine(3000, 20000, 1000, 3);
  rm.machine.add_transition(5, BigInt(1) << 62, -(BigInt(1) << 70), 6);
  expect_layout(rm.machine, FlatMachine(rm.machine));
}

TEST(FlatMachine, RebuildReusesTheLayoutForAnotherMachine) {
  const RandomUturnMachine large = random_machine(3000, 20000, 1'000'000, 4), small = random_machine(30, 50, 3, 5);
  FlatMachine f;
  f.rebuild(large.machine);
  expect_layout(large.machine, f);
  f.rebuild(small.machine);
  expect_layout(small.machine, f);
  f.rebuild(large.machine);
  expect_layout(large.machine, f);
}

// The image the index gives (the first transition with the image tuple), or none.
std::vector<TransitionId> images_by_index(const Machine& m, const Involution& inv, bool& ok) {
  const TransitionIndex index(m);
  std::vector<TransitionId> image(m.transition_count());
  ok = true;
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const auto u = index.find_negated(inv[m.transition(t).from], t, inv[m.transition(t).to]);
    if (!u) ok = false;
    else image[t] = *u;
  }
  return image;
}

TEST(FlatMachine, PairwiseConditionTwoAgreesWithTheIndex) {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    // Degrees of about 14 (direct scans), of about 80 (sort and merge), and several windows.
    const std::size_t states = seed < 2 ? 30 : seed == 2 ? 10 : 3000;
    const std::size_t pairs = seed < 2 ? 200 : seed == 2 ? 400 : 20000;
    RandomUturnMachine rm = random_machine(states, pairs, 2, 10 + seed);
    const Machine& m = rm.machine;
    // Repeated tuples (weights up to 2 repeat by themselves; one more copy of a pair).
    const Transition t = m.transition(7);
    rm.machine.add_transition(t.from, t.dx, t.dy, t.to);
    rm.machine.add_transition(rm.involution[t.from], -t.dx, -t.dy, rm.involution[t.to]);
    bool index_ok = false;
    const std::vector<TransitionId> expected = images_by_index(m, rm.involution, index_ok);
    ASSERT_TRUE(index_ok);
    const InvolutionCheck c = check_involution(m, rm.involution);
    ASSERT_TRUE(c.ok) << c.reason;
    EXPECT_EQ(c.image, expected) << "seed " << seed;
    // A transition whose image is missing: both answers say no.
    Machine broken = m;
    broken.add_transition(t.from, t.dx + 1000, t.dy, t.to);
    images_by_index(broken, rm.involution, index_ok);
    EXPECT_FALSE(index_ok);
    const InvolutionCheck b = check_involution(broken, rm.involution);
    EXPECT_FALSE(b.ok);
    EXPECT_NE(b.reason.find("condition 2"), std::string::npos) << b.reason;
  }
}

}  // namespace
}  // namespace footlab::automata
