#pragma once
// A machine laid out for the linear-time passes of App. A (Thm 2.2.2) and of conditions 1-2 of
// Def. 2.2.4: the transitions grouped by source state in compressed sparse rows, with flat
// arrays of packed targets and parities (what a breadth-first search reads), transition ids and
// weights, in that edge order; and the reverse adjacency.
//
// Built by a stable counting sort with no hashing and no allocation per transition. Directly,
// for a machine that fits one window or of at most direct_limit() transitions (whose arrays stay
// in the L3 cache): one pass counts the degrees, one pass over the machine (the only one that
// follows GMP's limb pointers) places every edge at its final position. Otherwise in two
// levels: one pass over the machine appends the edges to lists by window of consecutive source
// states (of targets for the reverse adjacency), a window's edges (about kWindowEdges of them)
// staying in the L2 cache, with no counting beforehand; then, window by window, its degrees are
// counted from its list and its edges placed. Weights that fit in 31 bits are laid out in 32
// bits (the records of the sort take 20 bytes instead of 28, the final arrays 20 bytes an edge
// instead of 28); the first wider weight stops that pass and the edges are laid out again with
// 64-bit weights.
#include <cstdint>
#include <vector>

#include "automata/machine.hpp"

namespace footlab::automata {

struct FlatMachine {
  // Up to this many edges (2^19; a quarter of it when a weight needs more than 31 bits) the
  // layout is placed directly, in one pass over the machine.
  static std::size_t direct_limit();

  FlatMachine() = default;
  explicit FlatMachine(const Machine& machine);
  // Lays out `machine` again, reusing the arrays (and the sort's scratch buffers) of the
  // previous layout: repeated timings pay for the algorithm, not for mapping fresh pages.
  // Machines of up to `direct_edges` transitions (a quarter with 64-bit weights, or of one
  // window) are placed directly.
  void rebuild(const Machine& machine, std::size_t direct_edges = direct_limit());

  const Machine* machine = nullptr;
  std::size_t states = 0;
  // Edge e in [out_begin[q], out_begin[q + 1]) is the transition id[e] from q, to target(e);
  // the edges of a state keep the order of the transitions.
  std::vector<std::uint32_t> out_begin, head, id;
  // Every weight fits in 62 bits (`small`): they are held as machine integers, both of an edge
  // side by side, in `narrow_weights` (8 bytes an edge) when every weight fits in 31 bits
  // (`narrow`), else in `weights` (16 bytes an edge); the other vector is empty. Narrow weights
  // halve what the layout writes and what conditions 1-2 read. Not small: both are empty and
  // the weights are read from the machine.
  bool small = true, narrow = true;
  struct Weights {
    std::int64_t dx, dy;
  };
  struct NarrowWeights {
    std::int32_t dx, dy;
  };
  std::vector<Weights> weights;
  std::vector<NarrowWeights> narrow_weights;
  // Calls f with the weights array of the layout (precondition: small), as NarrowWeights* or
  // Weights*: a pass over many edges is compiled for each width.
  template <class F>
  decltype(auto) with_weights(F&& f) const {
    return narrow ? f(narrow_weights.data()) : f(weights.data());
  }
  // The machine-integer weights of an edge (precondition: small).
  std::int64_t dx(std::uint32_t edge) const { return narrow ? narrow_weights[edge].dx : weights[edge].dx; }
  std::int64_t dy(std::uint32_t edge) const { return narrow ? narrow_weights[edge].dy : weights[edge].dy; }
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
  // The records of the two-level sort: 20 bytes with narrow weights, 28 (weights at 4-byte
  // alignment) otherwise.
  template <class Value>
  struct __attribute__((packed, aligned(4))) OutRecord {
    std::uint32_t from, head, id;
    Value dx, dy;
  };
  struct InRecord {
    std::uint32_t to, from;
  };
  // Lays out the edges with weights of type Value into `out` (directly after rebuild counted the
  // degrees, else in two levels counting them window by window); narrow, false as soon as a
  // weight does not fit in 31 bits; wide, false if one does not fit in 62 bits.
  template <class Value, class Stored>
  bool place_edges(std::size_t direct_edges, std::vector<OutRecord<Value>>& scratch, std::vector<Stored>& out);
  std::vector<std::uint32_t> cursor_;
  std::vector<OutRecord<std::int32_t>> narrow_scratch_;
  std::vector<OutRecord<std::int64_t>> out_scratch_;
  std::vector<InRecord> in_scratch_;
  std::vector<std::uint32_t> chunk_next_, window_end_;
  // Is a layout of `edges` edges placed directly (one window, or at most `direct_edges`)?
  bool direct(std::size_t edges, std::size_t direct_edges) const;
};

// Prefetches every cache line of [begin, end): a row of the layout at a random place (the
// partner q^T of a state in conditions 1-2) spans several lines.
inline void prefetch_range(const void* begin, const void* end) {
  const auto last = reinterpret_cast<std::uintptr_t>(end);
  for (auto line = reinterpret_cast<std::uintptr_t>(begin) & ~std::uintptr_t(63); line < last; line += 64)
    __builtin_prefetch(reinterpret_cast<const void*>(line));
}

}  // namespace footlab::automata
