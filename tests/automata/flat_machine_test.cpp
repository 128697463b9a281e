// The flat layout of automata/flat_machine.hpp against a reference that groups the transition
// ids by state, on machines that take the direct path and the two-level path; and
// conditions 1-2 checked on it (pairwise direct scans) against the hash index of uturn.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "automata/flat_machine.hpp"
#include "automata/uturn.hpp"
#include "automata/uturn_random.hpp"

namespace footlab::automata {
namespace {

// The edges of each state in transition order: the ids grouped by source (or target) state.
std::vector<TransitionId> sorted_ids(const Machine& m, bool by_target) {
  std::vector<std::vector<TransitionId>> by_state(m.state_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t)
    by_state[by_target ? m.transition(t).to : m.transition(t).from].push_back(t);
  std::vector<TransitionId> ids;
  for (const auto& list : by_state) ids.insert(ids.end(), list.begin(), list.end());
  return ids;
}

void expect_layout(const Machine& m, const FlatMachine& f) {
  ASSERT_EQ(f.states, m.state_count());
  ASSERT_EQ(f.edges(), m.transition_count());
  const std::vector<TransitionId> out = sorted_ids(m, false), in = sorted_ids(m, true);
  const BigInt limit = BigInt(1) << 62;
  bool small = true;
  for (const Transition& t : m.transitions()) small = small && abs(t.dx) < limit && abs(t.dy) < limit;
  EXPECT_EQ(f.small, small);
  const BigInt narrow_limit = BigInt(1) << 31;
  bool narrow = true;
  for (const Transition& t : m.transitions()) narrow = narrow && abs(t.dx) < narrow_limit && abs(t.dy) < narrow_limit;
  EXPECT_EQ(f.narrow, narrow);
  EXPECT_EQ(f.narrow_weights.size(), narrow ? f.edges() : 0);
  EXPECT_EQ(f.weights.size(), small && !narrow ? f.edges() : 0);
  // Edge by edge: the expected and the laid-out id, source, target, parities, weights, and
  // source of the reverse adjacency.
  std::vector<std::size_t> id(f.edges()), from(f.edges()), to(f.edges()), parity(f.edges()), in_from(f.edges());
  std::vector<std::size_t> got_id(f.edges()), got_from(f.edges()), got_to(f.edges()), got_parity(f.edges()),
      got_in_from(f.edges());
  std::vector<BigInt> dx(f.edges()), dy(f.edges()), got_dx(f.edges()), got_dy(f.edges());
  for (std::uint32_t e = 0; e < f.edges(); ++e) {
    const Transition& t = m.transition(out[e]);
    id[e] = out[e], got_id[e] = f.id[e];
    from[e] = t.from, got_from[e] = f.from(e);
    to[e] = t.to, got_to[e] = f.target(e);
    parity[e] = (mpz_odd_p(t.dx.get_mpz_t()) ? 1u : 0u) | (mpz_odd_p(t.dy.get_mpz_t()) ? 2u : 0u);
    got_parity[e] = f.parity(e);
    dx[e] = t.dx, got_dx[e] = f.weight_x(e);
    dy[e] = t.dy, got_dy[e] = f.weight_y(e);
    in_from[e] = m.transition(in[e]).from, got_in_from[e] = f.in_from[e];
  }
  EXPECT_EQ(got_id, id);
  EXPECT_EQ(got_from, from);
  EXPECT_EQ(got_to, to);
  EXPECT_EQ(got_parity, parity);
  EXPECT_EQ(got_dx, dx);
  EXPECT_EQ(got_dy, dy);
  EXPECT_EQ(got_in_from, in_from);
  // The first edge of q: the number of transitions from (into) states below q.
  std::vector<std::size_t> out_count(m.state_count() + 1, 0), in_count(m.state_count() + 1, 0);
  for (const Transition& t : m.transitions()) ++out_count[t.from + 1], ++in_count[t.to + 1];
  std::partial_sum(out_count.begin(), out_count.end(), out_count.begin());
  std::partial_sum(in_count.begin(), in_count.end(), in_count.begin());
  EXPECT_EQ(std::vector<std::size_t>(f.out_begin.begin(), f.out_begin.end()), out_count);
  EXPECT_EQ(std::vector<std::size_t>(f.in_begin.begin(), f.in_begin.end()), in_count);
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

TEST(FlatMachine, OneWindowLayoutGroupsTheEdgesBySource) {
  const RandomUturnMachine rm = random_machine(40, 300, 5, 1);
  expect_layout(rm.machine, FlatMachine(rm.machine));
}

// The layout by the two-level sort (what machines above FlatMachine::direct_limit() get).
FlatMachine two_level(const Machine& m) {
  FlatMachine f;
  f.rebuild(m, 0);
  return f;
}

TEST(FlatMachine, TwoLevelLayoutGroupsTheEdgesBySource) {
  // About 14 edges a state: a dozen windows of states.
  const RandomUturnMachine rm = random_machine(3000, 20000, 1'000'000, 2);
  expect_layout(rm.machine, two_level(rm.machine));
}

TEST(FlatMachine, DirectLayoutOfSeveralWindowsGroupsTheEdgesBySource) {
  const RandomUturnMachine rm = random_machine(3000, 20000, 1'000'000, 2);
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
  expect_layout(m, two_level(m));
}

TEST(FlatMachine, BigWeightsKeepTheMachineAsTheirStore) {
  RandomUturnMachine rm = random_machine(3000, 20000, 1000, 3);
  rm.machine.add_transition(5, BigInt(1) << 62, -(BigInt(1) << 70), 6);
  expect_layout(rm.machine, FlatMachine(rm.machine));
  expect_layout(rm.machine, two_level(rm.machine));
}

// Weights of 31 bits or more, found after most of the machine is laid out narrow: the layout is
// done again with 64-bit weights, directly and by the two-level sort.
TEST(FlatMachine, AWideWeightLateInTheMachineWidensTheLayout) {
  RandomUturnMachine rm = random_machine(3000, 20000, 1'000'000, 6);
  const BigInt edge = (BigInt(1) << 31) - 1;
  rm.machine.add_transition(8, edge, -edge, 9);  // still narrow: |w| < 2^31
  expect_layout(rm.machine, FlatMachine(rm.machine));
  EXPECT_TRUE(FlatMachine(rm.machine).narrow);
  rm.machine.add_transition(10, 1, -(BigInt(1) << 31), 11);
  // Direct, two-level, and direct while narrow but two-level in 64 bits (a quarter of the limit).
  FlatMachine mixed;
  mixed.rebuild(rm.machine, rm.machine.transition_count());
  for (const FlatMachine& f : {FlatMachine(rm.machine), two_level(rm.machine), mixed}) {
    expect_layout(rm.machine, f);
    EXPECT_FALSE(f.narrow);
    EXPECT_TRUE(f.small);
  }
}

TEST(FlatMachine, RebuildReusesTheLayoutForAnotherMachine) {
  const RandomUturnMachine large = random_machine(3000, 20000, 1'000'000, 4), small = random_machine(30, 50, 3, 5);
  FlatMachine f;
  f.rebuild(large.machine, 0);
  expect_layout(large.machine, f);
  f.rebuild(small.machine);
  expect_layout(small.machine, f);
  f.rebuild(large.machine);
  expect_layout(large.machine, f);
  f.rebuild(large.machine, 0);
  expect_layout(large.machine, f);
  // From narrow to 64-bit weights and back.
  const RandomUturnMachine wide = random_machine(3000, 20000, std::int64_t(1) << 40, 7);
  f.rebuild(wide.machine, 0);
  expect_layout(wide.machine, f);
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
    // The last seed with 64-bit weights (the layout is not narrow).
    RandomUturnMachine rm = random_machine(states, pairs, seed == 5 ? std::int64_t(1) << 40 : 2, 10 + seed);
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
    EXPECT_EQ(FlatMachine(m).narrow, seed != 5);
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
