#pragma once
// A machine laid out for the linear-time passes of App. A (Thm 2.2.2) and of conditions 1-2 of
// Def. 2.2.4: the transitions grouped by source state in compressed sparse rows, with flat
// arrays of packed targets and parities (what a breadth-first search reads), transition ids and
// weights, in that edge order; and the reverse adjacency.
//
// Built by a stable two-level counting sort with no hashing and no allocation per transition:
// one pass counts the degrees; one pass over the machine (the only one that follows GMP's limb
// pointers) scatters the edges into windows of consecutive source states, a window's edges
// (about kWindowEdges of them) staying in the L2 cache; one pass per window places them at
// their final positions. A machine that fits one window, or of at most direct_limit()
// transitions (whose arrays stay in the L3 cache), is placed directly in the pass over it.
#include <cstdint>
#include <vector>

#include "automata/machine.hpp"

namespace footlab::automata {

struct FlatMachine {
  // Up to this many edges (2^17) the layout is placed directly, in one pass over the machine.
  static std::size_t direct_limit();

  FlatMachine() = default;
  explicit FlatMachine(const Machine& machine);
  // Lays out `machine` again, reusing the arrays (and the sort's scratch buffers) of the
  // previous layout: repeated timings pay for the algorithm, not for mapping fresh pages.
  // Machines of up to `direct_edges` transitions (or of one window) are placed directly.
  void rebuild(const Machine& machine, std::size_t direct_edges = direct_limit());

  const Machine* machine = nullptr;
  std::size_t states = 0;
  // Edge e in [out_begin[q], out_begin[q + 1]) is the transition id[e] from q, to target(e);
  // the edges of a state keep the order of the transitions.
  std::vector<std::uint32_t> out_begin, head, id;
  // Every weight fits in 62 bits: then weights[e] holds them, both in one cache line (otherwise
  // it is empty and the weights are read from the machine).
  bool small = true;
  struct Weights {
    std::int64_t dx, dy;
  };
  std::vector<Weights> weights;
  // Reverse adjacency: the sources of the transitions into q, [in_begin[q], in_begin[q + 1]).
  std::vector<std::uint32_t> in_begin, in_from;

  std::size_t edges() const { return head.size(); }
  std::uint32_t target(std::uint32_t edge) const { return head[edge] >> 2; }
  // Bit 0: dx odd, bit 1: dy odd.
  unsigned parity(std::uint32_t edge) const { return head[edge] & 3u; }
  StateId from(std::uint32_t edge) const;  // by binary search in out_begin
  BigInt weight_x(std::uint32_t edge) const;
  BigInt weight_y(std::uint32_t edge) const;

 private:
  // 28 bytes (weights at 4-byte alignment): the two-level sort moves less memory.
  struct __attribute__((packed, aligned(4))) OutRecord {
    std::uint32_t from, head, id;
    std::int64_t dx, dy;
  };
  struct InRecord {
    std::uint32_t to, from;
  };
  std::vector<std::uint32_t> cursor_;
  std::vector<OutRecord> out_scratch_;
  std::vector<InRecord> in_scratch_;
};

// One pass reading both weights (their parity) of every transition of the machine: the floor of
// any algorithm that looks at its input, the baseline of app-a-linear and bench_automata.
long scan_weights(const Machine& machine);

}  // namespace footlab::automata
