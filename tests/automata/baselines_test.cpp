// The baselines of app-a-linear (automata/baselines.hpp) against direct recomputations: the
// parity count of the scan, and the search floor's reachable set by a fixpoint over the list of
// transitions (no adjacency, no queue).
#include <gtest/gtest.h>

#include "automata/baselines.hpp"
#include "automata/uturn_random.hpp"

namespace footlab::automata {
namespace {

SearchFloor::Result by_fixpoint(const Machine& m, StateId q0) {
  std::vector<char> reached(m.state_count(), 0);
  reached[q0] = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (const Transition& t : m.transitions())
      if (reached[t.from] && !reached[t.to]) reached[t.to] = 1, changed = true;
  }
  SearchFloor::Result r;
  for (char c : reached) r.reached += c;
  for (const Transition& t : m.transitions()) r.odd_edges += reached[t.from] && mpz_odd_p(t.dx.get_mpz_t());
  return r;
}

TEST(Baselines, ScanCountsOddWeights) {
  Machine m;
  const StateId a = m.add_state("a"), b = m.add_state("b");
  m.add_transition(a, 3, -2, b);
  m.add_transition(b, BigInt(1) << 100, -(BigInt(1) << 90) - 1, a);
  m.add_transition(b, -7, 5, b);
  EXPECT_EQ(scan_weights(m), 4);
}

TEST(Baselines, SearchFloorReachesWhatAFixpointReaches) {
  // A chain a -> b -> c with c -> a, and d, e reachable only from each other.
  Machine m;
  const StateId a = m.add_state("a"), b = m.add_state("b"), c = m.add_state("c"), d = m.add_state("d"),
                e = m.add_state("e");
  m.add_transition(a, 1, 0, b);
  m.add_transition(b, 2, 0, c);
  m.add_transition(c, -3, 0, a);
  m.add_transition(d, 5, 0, e);
  m.add_transition(e, 1, 0, d);
  m.add_transition(d, 1, 0, a);
  SearchFloor floor;
  const SearchFloor::Result from_a = floor.run(m, a);
  EXPECT_EQ(from_a.reached, 3u);
  EXPECT_EQ(from_a.odd_edges, 2u);
  const SearchFloor::Result from_d = floor.run(m, d);  // the same memory, another answer
  EXPECT_EQ(from_d.reached, 5u);
  EXPECT_EQ(from_d.odd_edges, 5u);
}

TEST(Baselines, SearchFloorAgreesOnRandomMachines) {
  SearchFloor floor;  // reused across machines of different sizes
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    support::Rng rng(seed);
    RandomUturnSpec spec;
    spec.states = 5 + seed * 7 % 40;
    spec.transitions = spec.states * (1 + seed % 4);
    spec.obstruction = seed % 2 ? Obstruction::unreachable : Obstruction::none;
    const RandomUturnMachine rm = random_uturn_machine(spec, rng);
    for (StateId q0 : {StateId(0), rm.machine.state_count() - 1}) {
      const SearchFloor::Result got = floor.run(rm.machine, q0), want = by_fixpoint(rm.machine, q0);
      EXPECT_EQ(got.reached, want.reached) << "seed " << seed << ", q0 " << q0;
      EXPECT_EQ(got.odd_edges, want.odd_edges) << "seed " << seed << ", q0 " << q0;
    }
  }
}

}  // namespace
}  // namespace footlab::automata
