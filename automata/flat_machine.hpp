#pragma once
// A machine laid out for the linear-time passes of App. A (Thm 2.2.2) and of conditions 1-2 of
// Def. 2.2.4: the transitions grouped by source state in compressed sparse rows, with flat
// arrays of targets, weights and parities in that order (a breadth-first search reads its
// edges contiguously), and the reverse adjacency. Built in one pass over the machine and a
// radix sort by state (digits of <= 11 bits, so that its scatters stay in the caches), with no
// hashing and no allocation per transition.
#include <cstdint>
#include <vector>

#include "automata/machine.hpp"

namespace footlab::automata {

struct FlatMachine {
  explicit FlatMachine(const Machine& machine);

  const Machine* machine;
  std::size_t states = 0;
  // Edge e in [out_begin[q], out_begin[q + 1]) is the transition id[e] from q to to[e]; the
  // edges of a state keep the order of the transitions.
  std::vector<std::uint32_t> out_begin, to, id;
  // Bit 0: dx odd, bit 1: dy odd.
  std::vector<std::uint8_t> parity;
  // Every weight fits in 62 bits: then dx[e], dy[e] hold them (otherwise they are empty and the
  // weights are read from the machine).
  bool small = true;
  std::vector<std::int64_t> dx, dy;
  // Reverse adjacency: the sources of the transitions into q, [in_begin[q], in_begin[q + 1]).
  std::vector<std::uint32_t> in_begin, in_from;

  std::size_t edges() const { return to.size(); }
  StateId from(std::uint32_t edge) const;  // by binary search in out_begin
  BigInt weight_x(std::uint32_t edge) const;
  BigInt weight_y(std::uint32_t edge) const;
};

// One pass reading both weights (their parity) of every transition of the machine: the floor of
// any algorithm that looks at its input, the baseline of app-a-linear and bench_automata.
long scan_weights(const Machine& machine);

}  // namespace footlab::automata
