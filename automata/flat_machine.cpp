#include "automata/flat_machine.hpp"

#include <algorithm>
#include <limits>

#include "support/error.hpp"

namespace footlab::automata {

namespace {
// Edges per window of the second level of the sort: the window's final arrays (4 + 4 + 8 or 16
// bytes per edge, 128-196 kB) stay well inside the L2 cache (1 MB on the reference machine;
// windows of 4,096, 16,384 and 32,768 edges measured slower at 10^6 edges, 64-bit weights).
constexpr std::size_t kWindowEdges = 8192;

// The value of a GMP integer read inline (no library call) when |v| < 2^bits (bits <= 62); `fits`
// is cleared otherwise (and the value is then meaningless).
template <unsigned bits>
inline std::int64_t small_value(mpz_srcptr z, bool& fits) {
  const int size = z->_mp_size;
  if (size == 0) return 0;
  const mp_limb_t limb = z->_mp_d[0];
  fits = fits && (size == 1 || size == -1) && limb < (mp_limb_t(1) << bits);
  const auto v = static_cast<std::int64_t>(limb & ((mp_limb_t(1) << bits) - 1));
  return size > 0 ? v : -v;
}
}  // namespace

// Up to how many edges the direct placement (one pass, writes at one place per state) beats
// the two-level sort: while the final arrays stay well inside the L3 cache that other processes
// share. Measured on the reference machine (32 MB L3, load 3-5): with narrow weights (20 bytes
// an edge) direct is faster at 10^5 edges (8 against 10 ns an edge), alike at 3*10^5 (16-21 ns
// both, noisy), the two-level sort faster at 10^6; with 64-bit weights (28 bytes an edge)
// direct was faster at 10^5, the two-level sort from 3*10^5 on, so those machines get a quarter
// of the limit. (sysconf reports a 256 MB L3 on this VM, so the cache size is not asked.)
std::size_t FlatMachine::direct_limit() { return std::size_t(1) << 19; }

namespace {
// log2 of the states per window: about kWindowEdges edges per window on average.
unsigned window_shift(std::size_t states, std::size_t edges) {
  const std::size_t per_window = std::max<std::size_t>(1, kWindowEdges * states / std::max<std::size_t>(edges, 1));
  unsigned shift = 0;
  while ((std::size_t(2) << shift) <= per_window) ++shift;
  return shift;
}
}  // namespace

FlatMachine::FlatMachine(const Machine& m) {
  rebuild(m);
  // A one-off layout: the scratch buffers are not kept.
  std::vector<std::uint32_t>().swap(cursor_);
  std::vector<OutRecord<std::int32_t>>().swap(narrow_scratch_);
  std::vector<OutRecord<std::int64_t>>().swap(out_scratch_);
  std::vector<InRecord>().swap(in_scratch_);
  std::vector<std::uint32_t>().swap(chunk_next_);
  std::vector<std::uint32_t>().swap(window_end_);
  if (weights.empty()) std::vector<Weights>().swap(weights);
  if (narrow_weights.empty()) std::vector<NarrowWeights>().swap(narrow_weights);
}

void FlatMachine::rebuild(const Machine& m, std::size_t direct_edges) {
  machine = &m;
  states = m.state_count();
  const auto& ts = m.transitions();
  const std::size_t n = ts.size();
  ensure(n < std::numeric_limits<std::uint32_t>::max() && states < (std::size_t(1) << 30),
         "FlatMachine: more than 2^32 transitions or 2^30 states");
  // For a direct layout (the narrow one is direct whenever the wide one is): the degrees
  // (reading only the states of each transition), then the first edge of every state. The
  // two-level sort counts them window by window instead.
  out_begin.assign(states + 1, 0);
  in_begin.assign(states + 1, 0);
  if (direct(n, direct_edges)) {
    for (const Transition& tr : ts) {
      ++out_begin[tr.from + 1];
      ++in_begin[tr.to + 1];
    }
    for (std::size_t q = 0; q < states; ++q) {
      out_begin[q + 1] += out_begin[q];
      in_begin[q + 1] += in_begin[q];
    }
  }
  head.resize(n);
  id.resize(n);
  in_from.resize(n);
  cursor_.resize(2 * states);
  // Narrow weights first; a weight of 31 bits or more stops that pass, and the edges are laid
  // out again with 64-bit weights (the pass then also finds whether they fit in 62 bits).
  small = true;
  narrow = place_edges(direct_edges, narrow_scratch_, narrow_weights);
  if (narrow) {
    weights.clear();
  } else {
    narrow_weights.clear();
    if (!place_edges(direct_edges, out_scratch_, weights)) small = false, weights.clear();
  }
}

template <class Value, class Stored>
bool FlatMachine::place_edges(std::size_t direct_edges, std::vector<OutRecord<Value>>& scratch,
                              std::vector<Stored>& out) {
  constexpr bool kNarrow = sizeof(Value) == 4;
  constexpr unsigned kBits = kNarrow ? 31 : 62;
  const auto& ts = machine->transitions();
  const std::size_t n = ts.size();
  out.resize(n);
  bool fits = true;
  // Second level: the next free edge of every state (forward and reverse).
  auto reset_cursors = [&] {
    std::copy(out_begin.begin(), out_begin.end() - 1, cursor_.begin());
    std::copy(in_begin.begin(), in_begin.end() - 1, cursor_.begin() + static_cast<std::ptrdiff_t>(states));
  };
  auto place = [&](std::uint32_t from, std::uint32_t packed, std::uint32_t t, Value x, Value y) {
    const std::uint32_t e = cursor_[from]++;
    head[e] = packed;
    id[e] = t;
    out[e] = Stored{x, y};
  };
  auto place_in = [&](std::uint32_t to, std::uint32_t from) { in_from[cursor_[states + to]++] = from; };
  // The pass over the machine: source, packed target and parities, id, weights. Narrow, it stops
  // at the first weight that does not fit; wide, it lays out all edges and says whether they fit.
  auto read = [&](auto&& emit) {
    constexpr std::size_t kAhead = 8;  // limbs prefetched this many transitions ahead
    for (std::size_t t = 0; t < n; ++t) {
      if (t + kAhead < n) {
        __builtin_prefetch(ts[t + kAhead].dx.get_mpz_t()->_mp_d);
        __builtin_prefetch(ts[t + kAhead].dy.get_mpz_t()->_mp_d);
      }
      const Transition& tr = ts[t];
      const mpz_srcptr x = tr.dx.get_mpz_t(), y = tr.dy.get_mpz_t();
      const auto from = static_cast<std::uint32_t>(tr.from), to = static_cast<std::uint32_t>(tr.to);
      const auto packed = static_cast<std::uint32_t>(to << 2 | mpz_odd_p(x) | mpz_odd_p(y) << 1);
      const auto vx = static_cast<Value>(small_value<kBits>(x, fits));
      const auto vy = static_cast<Value>(small_value<kBits>(y, fits));
      if (kNarrow && !fits) return false;
      emit(from, to, packed, static_cast<std::uint32_t>(t), vx, vy);
    }
    return fits;
  };
  if (direct(n, kNarrow ? direct_edges : direct_edges / 4)) {
    reset_cursors();
    return read([&](std::uint32_t from, std::uint32_t to, std::uint32_t packed, std::uint32_t t, Value x, Value y) {
      place(from, packed, t, x, y);
      place_in(to, from);
    });
  }
  // First level: the one pass over the machine appends every edge to the list of its source's
  // window (of its target's window for the reverse adjacency), in transition order, with no
  // counting: a list is a chain of chunks of kChunk records taken in turn from one pool, chunk
  // w the first of window w. (A separate pass counting the degrees first would read the machine
  // once more, from memory beyond the caches; counting in this pass would add random updates of
  // two arrays of the size of the states to the scattered writes.)
  constexpr std::size_t kChunk = 1024;
  const unsigned shift = window_shift(states, n);
  const std::size_t windows = ((states - 1) >> shift) + 1;
  const std::size_t chunks = n / kChunk + windows + 1;
  ensure(chunks * kChunk < std::numeric_limits<std::uint32_t>::max(), "FlatMachine: too many transitions");
  scratch.resize(chunks * kChunk);
  in_scratch_.resize(chunks * kChunk);
  chunk_next_.resize(2 * chunks);
  window_end_.resize(2 * windows);
  std::uint32_t* const next_out = chunk_next_.data();
  std::uint32_t* const next_in = next_out + chunks;
  std::uint32_t* const end_out = window_end_.data();  // the next free record of each list
  std::uint32_t* const end_in = end_out + windows;
  for (std::size_t w = 0; w < windows; ++w) end_out[w] = end_in[w] = static_cast<std::uint32_t>(w * kChunk);
  std::uint32_t free_out = static_cast<std::uint32_t>(windows), free_in = free_out;
  OutRecord<Value>* const out_records = scratch.data();
  InRecord* const in_records = in_scratch_.data();
  auto append = [](std::uint32_t& end, std::uint32_t& free, std::uint32_t* next) {
    if (++end % kChunk != 0) return;
    next[end / kChunk - 1] = free;
    end = static_cast<std::uint32_t>(free++ * kChunk);
  };
  const bool all_fit =
      read([&](std::uint32_t from, std::uint32_t to, std::uint32_t packed, std::uint32_t t, Value x, Value y) {
        std::uint32_t& out_end = end_out[from >> shift];
        out_records[out_end] = OutRecord<Value>{from, packed, t, x, y};
        append(out_end, free_out, next_out);
        std::uint32_t& in_end = end_in[to >> shift];
        in_records[in_end] = InRecord{to, from};
        append(in_end, free_in, next_in);
      });
  if (kNarrow && !all_fit) return false;
  // Second level, window by window: the degrees of its states counted from its list (which then
  // stays in the L2 cache), their first edges (after those of the windows before), and every
  // edge of the list placed at its final position.
  auto each = [](std::size_t w, std::uint32_t end, const std::uint32_t* next, auto&& visit) {
    for (std::size_t c = w;; c = next[c]) {
      const bool last = c == end / kChunk;
      for (std::size_t i = c * kChunk, stop = last ? end : (c + 1) * kChunk; i < stop; ++i) visit(i);
      if (last) return;
    }
  };
  // (The degrees may have been counted for a narrow direct layout that a wide weight stopped.)
  std::fill(out_begin.begin(), out_begin.end(), 0);
  std::fill(in_begin.begin(), in_begin.end(), 0);
  for (std::size_t w = 0; w < windows; ++w) {
    const std::size_t q0 = w << shift, q1 = std::min(states, (w + 1) << shift);
    each(w, end_out[w], next_out, [&](std::size_t i) { ++out_begin[out_records[i].from + 1]; });
    each(w, end_in[w], next_in, [&](std::size_t i) { ++in_begin[in_records[i].to + 1]; });
    for (std::size_t q = q0; q < q1; ++q) {
      out_begin[q + 1] += out_begin[q];
      in_begin[q + 1] += in_begin[q];
      cursor_[q] = out_begin[q];
      cursor_[states + q] = in_begin[q];
    }
    each(w, end_out[w], next_out, [&](std::size_t i) {
      const OutRecord<Value>& r = out_records[i];
      place(r.from, r.head, r.id, r.dx, r.dy);
    });
    each(w, end_in[w], next_in, [&](std::size_t i) { place_in(in_records[i].to, in_records[i].from); });
  }
  return all_fit;
}

bool FlatMachine::direct(std::size_t edges, std::size_t direct_edges) const {
  return states <= (std::size_t(1) << window_shift(states, edges)) || edges <= direct_edges;
}

StateId FlatMachine::from(std::uint32_t edge) const {
  return static_cast<StateId>(std::upper_bound(out_begin.begin(), out_begin.end(), edge) - out_begin.begin() - 1);
}

BigInt FlatMachine::weight_x(std::uint32_t e) const {
  return small ? BigInt(static_cast<long>(dx(e))) : machine->transition(id[e]).dx;
}

BigInt FlatMachine::weight_y(std::uint32_t e) const {
  return small ? BigInt(static_cast<long>(dy(e))) : machine->transition(id[e]).dy;
}

}  // namespace footlab::automata
