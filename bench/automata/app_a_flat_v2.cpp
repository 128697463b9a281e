// The implementation of App. A and of conditions 1-2 as it was before the third round of issue
// 19 (commit f7af29b: the two-level layout, a separate pass counting the degrees, 64-bit weights,
// rows prefetched by their first cache line), frozen here as the third baseline of bench_automata
// (`v2`). Not used by footlab itself; a copy of automata/flat_machine.cpp, the flat parts of
// automata/uturn.cpp and automata/universal.cpp at that commit, renamed.
#include "bench/automata/app_a_flat_v2.hpp"

#include <algorithm>
#include <limits>

#include "support/error.hpp"

namespace footlab::automata::flat_v2 {

struct FlatMachine {
  // Up to this many edges (2^17) the layout is placed directly, in one pass over the machine.
  static std::size_t direct_limit();

  FlatMachine() = default;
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


namespace {
// Edges per window of the second level of the sort: the window's final arrays (4 + 4 + 16
// bytes per edge) stay within half of a 512 kB L2 cache.
constexpr std::size_t kWindowEdges = 8192;

// The value of a GMP integer read inline (no library call) when |v| < 2^62; `fits` is cleared
// otherwise (and the value is then meaningless).
inline std::int64_t small_value(mpz_srcptr z, bool& fits) {
  const int size = z->_mp_size;
  if (size == 0) return 0;
  const mp_limb_t limb = z->_mp_d[0];
  fits = fits && (size == 1 || size == -1) && limb < (mp_limb_t(1) << 62);
  const auto v = static_cast<std::int64_t>(limb & ((mp_limb_t(1) << 62) - 1));
  return size > 0 ? v : -v;
}
}  // namespace

// Up to how many edges the direct placement (one pass, writes at one place per state) beats
// the two-level sort: while the final arrays (3 MB) stay well inside the L3 cache that other
// processes share. Measured on the reference machine (32 MB L3, loaded): direct is faster at
// 10^5 edges, the two-level sort from 3*10^5 on. (sysconf reports a 256 MB L3 on this VM, so
// the cache size is not asked.)
std::size_t FlatMachine::direct_limit() { return std::size_t(1) << 17; }

namespace {
// log2 of the states per window: about kWindowEdges edges per window on average.
unsigned window_shift(std::size_t states, std::size_t edges) {
  const std::size_t per_window = std::max<std::size_t>(1, kWindowEdges * states / std::max<std::size_t>(edges, 1));
  unsigned shift = 0;
  while ((std::size_t(2) << shift) <= per_window) ++shift;
  return shift;
}
}  // namespace

void FlatMachine::rebuild(const Machine& m, std::size_t direct_edges) {
  machine = &m;
  states = m.state_count();
  const auto& ts = m.transitions();
  const std::size_t n = ts.size();
  ensure(n < std::numeric_limits<std::uint32_t>::max() && states < (std::size_t(1) << 30),
         "FlatMachine: more than 2^32 transitions or 2^30 states");
  // Degrees (reading only the states of each transition), then the first edge of every state.
  out_begin.assign(states + 1, 0);
  in_begin.assign(states + 1, 0);
  for (const Transition& tr : ts) {
    ++out_begin[tr.from + 1];
    ++in_begin[tr.to + 1];
  }
  for (std::size_t q = 0; q < states; ++q) {
    out_begin[q + 1] += out_begin[q];
    in_begin[q + 1] += in_begin[q];
  }
  head.resize(n);
  id.resize(n);
  weights.resize(n);
  in_from.resize(n);
  small = true;
  // Second level: the next free edge of every state (forward and reverse).
  cursor_.resize(2 * states);
  auto reset_cursors = [&] {
    std::copy(out_begin.begin(), out_begin.end() - 1, cursor_.begin());
    std::copy(in_begin.begin(), in_begin.end() - 1, cursor_.begin() + static_cast<std::ptrdiff_t>(states));
  };
  auto place = [&](std::uint32_t from, std::uint32_t packed, std::uint32_t t, std::int64_t x, std::int64_t y) {
    const std::uint32_t e = cursor_[from]++;
    head[e] = packed;
    id[e] = t;
    weights[e] = Weights{x, y};
  };
  auto place_in = [&](std::uint32_t to, std::uint32_t from) { in_from[cursor_[states + to]++] = from; };
  // The pass over the machine: source, packed target and parities, id, weights.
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
      emit(from, to, packed, static_cast<std::uint32_t>(t), small_value(x, small), small_value(y, small));
    }
  };
  const unsigned shift = window_shift(states, n);
  const std::size_t windows = states == 0 ? 0 : ((states - 1) >> shift) + 1;
  reset_cursors();
  if (windows <= 1 || n <= direct_edges) {
    read([&](std::uint32_t from, std::uint32_t to, std::uint32_t packed, std::uint32_t t, std::int64_t x,
             std::int64_t y) {
      place(from, packed, t, x, y);
      place_in(to, from);
    });
  } else {
    // First level: the edges grouped by window of the source (of the target for the reverse
    // adjacency), in transition order; a window of states starts where its first state's edges do.
    out_scratch_.resize(n);
    in_scratch_.resize(n);
    std::vector<std::uint32_t>& window_cursor = cursor_;  // the states' cursors are set after
    for (std::size_t w = 0; w < windows; ++w) {
      window_cursor[w] = out_begin[w << shift];
      window_cursor[states + w] = in_begin[w << shift];
    }
    read([&](std::uint32_t from, std::uint32_t to, std::uint32_t packed, std::uint32_t t, std::int64_t x,
             std::int64_t y) {
      out_scratch_[window_cursor[from >> shift]++] = OutRecord{from, packed, t, x, y};
      in_scratch_[window_cursor[states + (to >> shift)]++] = InRecord{to, from};
    });
    reset_cursors();
    for (const OutRecord& r : out_scratch_) place(r.from, r.head, r.id, r.dx, r.dy);
    for (const InRecord& r : in_scratch_) place_in(r.to, r.from);
  }
  if (!small) {
    std::vector<Weights>().swap(weights);
  }
}

StateId FlatMachine::from(std::uint32_t edge) const {
  return static_cast<StateId>(std::upper_bound(out_begin.begin(), out_begin.end(), edge) - out_begin.begin() - 1);
}

BigInt FlatMachine::weight_x(std::uint32_t e) const {
  return small ? BigInt(static_cast<long>(weights[e].dx)) : machine->transition(id[e]).dx;
}

BigInt FlatMachine::weight_y(std::uint32_t e) const {
  return small ? BigInt(static_cast<long>(weights[e].dy)) : machine->transition(id[e]).dy;
}


namespace {
std::string no_image_reason(const Machine& m, const Involution& inv, TransitionId t) {
  const Transition& tr = m.transition(t);
  return "condition 2 of Def. 2.2.4 fails: transition (" + m.state_name(tr.from) + ", " + tr.dx.get_str() + ", " +
         tr.dy.get_str() + ", " + m.state_name(tr.to) + ") has no image (" + m.state_name(inv[tr.from]) + ", " +
         BigInt(-tr.dx).get_str() + ", " + BigInt(-tr.dy).get_str() + ", " + m.state_name(inv[tr.to]) + ")";
}

// Condition 2 with machine-integer weights, pair by pair {q, q^T} on the flat layout: the image
// (q'^T, -x, -y) of every edge of q must be an edge (target, x, y) of q^T, and the other way
// round, both checked while the two rows are in the cache (the row of q^T, at a random place,
// prefetched a few pairs ahead). No hashing: a state of degree d <= kDirect is matched by a
// direct scan of the (contiguous) edges of q^T, at most kDirect comparisons per edge; a larger
// one by sorting both lists and merging, O(d log d). Among repeated tuples the first transition
// is the image, as with the index.
bool images_by_merge(const FlatMachine& f, const Involution& inv, InvolutionCheck& out) {
  constexpr std::uint32_t kDirect = 32;
  constexpr std::uint32_t kAhead = 16;
  std::vector<std::uint32_t> image_of(f.states);  // the involution in 4 bytes a state
  for (StateId q = 0; q < f.states; ++q) image_of[q] = static_cast<std::uint32_t>(inv[q]);
  struct Key {
    std::uint32_t to;
    std::int64_t dx, dy;
    std::uint32_t edge;
  };
  auto before = [](const Key& a, const Key& b) {  // the tuple only
    return a.to != b.to ? a.to < b.to : a.dx != b.dx ? a.dx < b.dx : a.dy < b.dy;
  };
  auto before_or_first = [&](const Key& a, const Key& b) {  // ties: the first transition first
    return before(a, b) || (!before(b, a) && a.edge < b.edge);
  };
  std::vector<Key> images, edges;
  auto fail = [&](std::uint32_t e) {
    out.reason = no_image_reason(*f.machine, inv, f.id[e]);
    return false;
  };
  // The first edge (target, x, y) among the edges [p0, p1) of p = q^T that is the image of edge e
  // of q (p1 if none).
  auto find_image = [&](std::uint32_t e, std::uint32_t p0, std::uint32_t p1) {
    const std::uint32_t to = image_of[f.target(e)];
    const std::int64_t dx = -f.weights[e].dx, dy = -f.weights[e].dy;
    std::uint32_t u = p0;
    while (u < p1 && !(f.target(u) == to && f.weights[u].dx == dx && f.weights[u].dy == dy)) ++u;
    return u;
  };
  // The images of the edges of q among the edges of p = q^T, and (p != q) the other way round.
  // Direct scans: where edge e of q has the image u, the image of u is the first edge of q
  // with the tuple of e, that is the first e that hits u; only the edges of p that no edge hits
  // (repeated tuples, or a missing image) are looked for.
  auto match_direct = [&](std::uint32_t q0, std::uint32_t q1, std::uint32_t p0, std::uint32_t p1, bool pair) {
    std::uint32_t hit = 0;  // bit u - p0: edge u of p is the image of an edge of q
    for (std::uint32_t e = q0; e < q1; ++e) {
      const std::uint32_t u = find_image(e, p0, p1);
      if (u == p1) return fail(e);
      out.edge_image[e] = u;
      const std::uint32_t bit = std::uint32_t(1) << (u - p0);
      if (pair && !(hit & bit)) hit |= bit, out.edge_image[u] = e;
    }
    for (std::uint32_t u = p0; pair && u < p1; ++u) {
      if (hit >> (u - p0) & 1u) continue;
      const std::uint32_t e = find_image(u, q0, q1);
      if (e == q1) return fail(u);
      out.edge_image[u] = e;
    }
    return true;
  };
  auto match_sorted = [&](std::uint32_t q0, std::uint32_t q1, std::uint32_t p0, std::uint32_t p1) {
    images.clear();
    edges.clear();
    for (std::uint32_t e = q0; e < q1; ++e) images.push_back(Key{image_of[f.target(e)], -f.weights[e].dx, -f.weights[e].dy, e});
    for (std::uint32_t e = p0; e < p1; ++e) edges.push_back(Key{f.target(e), f.weights[e].dx, f.weights[e].dy, e});
    std::sort(images.begin(), images.end(), before);
    std::sort(edges.begin(), edges.end(), before_or_first);
    std::size_t j = 0;
    for (const Key& image : images) {
      while (j < edges.size() && before(edges[j], image)) ++j;
      if (j == edges.size() || before(image, edges[j])) return fail(image.edge);
      out.edge_image[image.edge] = edges[j].edge;
    }
    return true;
  };
  auto match = [&](std::uint32_t q, std::uint32_t p) {
    const std::uint32_t q0 = f.out_begin[q], q1 = f.out_begin[q + 1], p0 = f.out_begin[p], p1 = f.out_begin[p + 1];
    if (q1 - q0 <= kDirect && p1 - p0 <= kDirect) return match_direct(q0, q1, p0, p1, p != q);
    return match_sorted(q0, q1, p0, p1) && (p == q || match_sorted(p0, p1, q0, q1));
  };
  const auto states = static_cast<std::uint32_t>(f.states);
  for (std::uint32_t q = 0; q < states; ++q) {
    if (q + kAhead < states) __builtin_prefetch(f.out_begin.data() + image_of[q + kAhead]);
    if (q + kAhead / 2 < states) {
      for (std::uint32_t e = f.out_begin[q + kAhead / 2], end = f.out_begin[q + kAhead / 2 + 1]; e < end; ++e)
        __builtin_prefetch(image_of.data() + f.target(e));
      const std::uint32_t e = f.out_begin[image_of[q + kAhead / 2]];
      __builtin_prefetch(f.head.data() + e);
      __builtin_prefetch(f.weights.data() + e);
    }
    const std::uint32_t p = image_of[q];
    if (p < q) continue;  // the pair was checked at p
    if (!match(q, p)) return false;
  }
  return true;
}
}  // namespace

namespace {

constexpr std::uint32_t kRoot = std::numeric_limits<std::uint32_t>::max();
// How many queue entries ahead a search prefetches: first the CSR row bounds of the vertex that
// far ahead, then, half as far ahead, its edges (whose row bounds are then in the cache).
constexpr std::size_t kAhead = 16;

inline void prefetch(const void* p) { __builtin_prefetch(p); }

// A bit per state or vertex: the searches' "seen" sets stay in the L1 cache.
class Bits {
 public:
  explicit Bits(std::size_t n) : words_((n + 63) / 64, 0) {}
  bool test(std::size_t i) const { return words_[i / 64] >> (i % 64) & 1u; }
  // Sets bit i; true if it was clear.
  bool set(std::size_t i) {
    const std::uint64_t bit = std::uint64_t(1) << (i % 64);
    const bool was_clear = !(words_[i / 64] & bit);
    words_[i / 64] |= bit;
    return was_clear;
  }

 private:
  std::vector<std::uint64_t> words_;
};

// One coordinate of steps 2-3: the first counter x, or the sheared second counter y - a x of
// step 4. Parities come from the flat bits, weights from the flat arrays (machine integers)
// when they fit, exact big integers otherwise.
struct Coordinate {
  const FlatMachine& f;
  bool sheared = false;
  BigInt a;  // the shear (sheared only)
  bool a_odd = false;

  unsigned odd(std::uint32_t e) const { return odd_of_parity(f.parity(e)); }
  // From the parity bits p of an edge (bit 0: dx odd, bit 1: dy odd).
  unsigned odd_of_parity(unsigned p) const { return sheared ? ((p >> 1) ^ (a_odd & p)) & 1u : p & 1u; }
  BigInt value(std::uint32_t e) const {
    if (!sheared) return f.weight_x(e);
    return f.weight_y(e) - a * f.weight_x(e);
  }
};

// Breadth-first search on the doubled graph of Fig. A.1 from (q0, even): vertex 2q + parity,
// an edge of parity p goes from (q1, e) to (q2, e xor p). parent[v] is the edge that reached v
// (kRoot at the root, meaningless where seen is clear). Stops once (q0, odd) is reached if
// asked. (The thesis lists the odd edges as (q1^odd, q2^even) and (q1^even, q2^even); the
// second must be (q1^even, q2^odd).)
struct DoubledSearch {
  std::vector<std::uint32_t> parent;
  Bits seen;
};
DoubledSearch doubled_search(const FlatMachine& f, StateId q0, const Coordinate& w, bool stop_at_odd) {
  DoubledSearch s{std::vector<std::uint32_t>(2 * f.states), Bits(2 * f.states)};
  std::vector<std::uint32_t> queue;
  queue.reserve(2 * f.states);
  const std::uint32_t root = static_cast<std::uint32_t>(2 * q0), odd_root = root + 1;
  s.parent[root] = kRoot;
  s.seen.set(root);
  queue.push_back(root);
  const std::uint32_t* begin = f.out_begin.data();
  const std::uint32_t* head = f.head.data();
  for (std::size_t h = 0; h < queue.size(); ++h) {
    if (h + kAhead < queue.size()) prefetch(begin + (queue[h + kAhead] >> 1));
    if (h + kAhead / 2 < queue.size()) prefetch(head + begin[queue[h + kAhead / 2] >> 1]);
    const std::uint32_t v = queue[h], q = v >> 1, side = v & 1u;
    for (std::uint32_t e = begin[q], end = begin[q + 1]; e < end; ++e) {
      const std::uint32_t packed = head[e];
      const std::uint32_t u = 2 * (packed >> 2) + (side ^ w.odd_of_parity(packed & 3u));
      if (!s.seen.set(u)) continue;
      s.parent[u] = e;
      queue.push_back(u);
    }
    if (stop_at_odd && s.seen.test(odd_root)) break;
  }
  return s;
}

// The closed walk at q0 of odd weight that the search found: the tree path (q0, 0) -> (q0, 1).
Path odd_cycle(const FlatMachine& f, const DoubledSearch& s, StateId q0, const Coordinate& w) {
  Path path;
  for (std::uint32_t v = static_cast<std::uint32_t>(2 * q0 + 1); s.parent[v] != kRoot;) {
    const std::uint32_t e = s.parent[v];
    path.push_back(f.id[e]);
    v = static_cast<std::uint32_t>(2 * f.from(e)) + ((v & 1u) ^ w.odd(e));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// States reaching q0 (reverse adjacency).
Bits reaching(const FlatMachine& f, StateId q0) {
  Bits seen(f.states);
  std::vector<std::uint32_t> queue;
  queue.reserve(f.states);
  seen.set(q0);
  queue.push_back(static_cast<std::uint32_t>(q0));
  const std::uint32_t* begin = f.in_begin.data();
  const std::uint32_t* from = f.in_from.data();
  for (std::size_t h = 0; h < queue.size(); ++h) {
    if (h + kAhead < queue.size()) prefetch(begin + queue[h + kAhead]);
    if (h + kAhead / 2 < queue.size()) prefetch(from + begin[queue[h + kAhead / 2]]);
    for (std::uint32_t i = begin[queue[h]], end = begin[queue[h] + 1]; i < end; ++i)
      if (seen.set(from[i])) queue.push_back(from[i]);
  }
  return seen;
}

// Is the coordinate's weight of edge e divisible by g > 0? Machine integers when they fit.
class Divisibility {
 public:
  explicit Divisibility(const Coordinate& w) : w_(w) {}
  void set_modulus(const BigInt& g) {
    g_ = g;
    fast_ = w_.f.small && mpz_fits_slong_p(g.get_mpz_t());
    if (!fast_) return;
    gs_ = g.get_si();
    BigInt r;
    mpz_fdiv_r(r.get_mpz_t(), w_.a.get_mpz_t(), g.get_mpz_t());
    a_mod_ = r.get_si();
  }
  bool divides(std::uint32_t e) const {
    if (fast_) {
      const FlatMachine::Weights& wt = w_.f.weights[e];
      const __int128 v = w_.sheared ? static_cast<__int128>(wt.dy) - static_cast<__int128>(a_mod_) * wt.dx
                                    : static_cast<__int128>(wt.dx);
      return v % gs_ == 0;
    }
    const BigInt v = w_.value(e);
    return mpz_divisible_p(v.get_mpz_t(), g_.get_mpz_t()) != 0;
  }

 private:
  const Coordinate& w_;
  BigInt g_;
  bool fast_ = false;
  std::int64_t gs_ = 1, a_mod_ = 0;
};

std::size_t edges_inside(const FlatMachine& f, const Bits& comp) {
  std::size_t inside = 0;
  for (std::size_t q = 0; q < f.states; ++q)
    if (comp.test(q))
      for (std::uint32_t e = f.out_begin[q], end = f.out_begin[q + 1]; e < end; ++e) inside += comp.test(f.target(e));
  return inside;
}

// Step 3: gcd of the component's weights with Bezout coefficients, in one pass over the edges
// inside the component. The running gcd changes at most log2(max weight) + 1 times; only those
// steps get a coefficient, found by back substitution (coefficient of step k =
// u_k x prod_{j > k} s_j). Once the gcd is 1 it cannot change: the pass stops there.
void gcd_with_bezout(const FlatMachine& f, const Bits& comp, const Coordinate& w, CoordinateCertificate& c) {
  struct Step {
    TransitionId t;
    BigInt s, u, value;  // new gcd = s x old gcd + u x value
  };
  std::vector<Step> steps;
  BigInt g = 0;
  Divisibility divisibility(w);
  for (std::size_t q = 0; q < f.states && g != 1; ++q) {
    if (!comp.test(q)) continue;
    for (std::uint32_t e = f.out_begin[q], end = f.out_begin[q + 1]; e < end && g != 1; ++e) {
      if (!comp.test(f.target(e))) continue;
      if (sgn(g) != 0 && divisibility.divides(e)) continue;
      BigInt value = w.value(e);
      if (sgn(value) == 0) continue;
      Step step{f.id[e], 0, 0, value};
      BigInt next;
      mpz_gcdext(next.get_mpz_t(), step.s.get_mpz_t(), step.u.get_mpz_t(), g.get_mpz_t(), value.get_mpz_t());
      g = next;
      divisibility.set_modulus(g);
      steps.push_back(std::move(step));
    }
  }
  c.gcd = g;
  c.bezout.clear();
  BigInt multiplier = 1, sum = 0;
  for (std::size_t k = steps.size(); k-- > 0;) {
    BigInt coefficient = multiplier * steps[k].u;
    sum += coefficient * steps[k].value;
    if (sgn(coefficient) != 0) c.bezout.emplace_back(steps[k].t, std::move(coefficient));
    multiplier *= steps[k].s;
  }
  ensure(sum == g, "gcd_with_bezout: the Bezout identity does not hold");
}

BigInt path_weight(const Machine& m, const Path& p, const Coordinate& w) {
  BigInt s = 0;
  for (TransitionId t : p) {
    const Transition& tr = m.transition(t);
    s += w.sheared ? BigInt(tr.dy - w.a * tr.dx) : tr.dx;
  }
  return s;
}
}  // namespace

namespace {
UniversalResult decide_universal(const FlatMachine& f, StateId q0) {
  const Machine& m = *f.machine;
  const auto start = std::chrono::steady_clock::now();
  UniversalResult r;
  r.source = q0;
  auto finish = [&](UniversalStep step) {
    r.failed_step = step;
    r.universal = step == UniversalStep::none;
    if (r.universal) r.reason = "steps 1-4 of Appendix A pass";
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  // Step 1 and step 2 for x in one search: the doubled graph's search from (q0, even), run to
  // the end, reaches (q, some parity) for every state q reachable from q0. A closed walk at q0
  // stays inside q0's component, so the odd cycle needs no restriction to it.
  const Coordinate x{f, false, 0, false};
  const DoubledSearch search_x = doubled_search(f, q0, x, false);
  for (StateId q = 0; q < f.states; ++q) {
    if (!search_x.seen.test(2 * q) && !search_x.seen.test(2 * q + 1)) {
      r.reason = "state " + m.state_name(q) + " is not reachable from " + m.state_name(q0) + " (step 1)";
      return finish(UniversalStep::unreachable_state);
    }
  }
  const Bits component = reaching(f, q0);  // every state is reachable: the component is what reaches q0
  r.in_component.resize(f.states);
  for (StateId q = 0; q < f.states; ++q) r.component_states += r.in_component[q] = component.test(q);
  r.component_transitions = edges_inside(f, component);
  // Steps 2-3 for one coordinate; UniversalStep::none when both pass.
  auto coordinate_steps = [&](const Coordinate& w, const DoubledSearch& search, bool second,
                              CoordinateCertificate& c) {
    const std::string counter = second ? "the sheared second counter y - a x" : "the first counter x";
    if (!search.seen.test(2 * q0 + 1)) {
      r.reason = "no closed walk at " + m.state_name(q0) + " has an odd displacement in " + counter + " (step " +
                 std::string(second ? "4" : "2") + ", doubled graph of Fig. A.1)";
      return second ? UniversalStep::no_odd_y : UniversalStep::no_odd_x;
    }
    c.odd_cycle = odd_cycle(f, search, q0, w);
    c.odd_weight = path_weight(m, c.odd_cycle, w);
    gcd_with_bezout(f, component, w, c);
    if (c.gcd != 1) {
      r.reason = "the gcd of the displacements in " + counter + " of the component of " + m.state_name(q0) + " is " +
                 c.gcd.get_str() + ", not 1 (step " + std::string(second ? "4" : "3") + ")";
      return second ? UniversalStep::gcd_y : UniversalStep::gcd_x;
    }
    return UniversalStep::none;
  };
  UniversalStep step = coordinate_steps(x, search_x, false, r.x);
  if (step != UniversalStep::none) return finish(step);
  // Step 4: the closed walk O - k sum c_t D_t, D_t of displacement 2 d_t (proof of step 3),
  // has x-displacement 2k + 1 - 2k = 1 and y-displacement a.
  const BigInt k = (r.x.odd_weight - 1) / 2;  // exact: odd_weight is odd
  BigInt two_y = 0, odd_y = 0;
  for (const auto& [t, c] : r.x.bezout) two_y += 2 * c * m.transition(t).dy;
  for (TransitionId t : r.x.odd_cycle) odd_y += m.transition(t).dy;
  r.shear = odd_y - k * two_y;
  const Coordinate y{f, true, r.shear, mpz_odd_p(r.shear.get_mpz_t()) != 0};
  step = coordinate_steps(y, doubled_search(f, q0, y, true), true, r.y);
  return finish(step);
}

}  // namespace

struct AppendixA::Impl {
  FlatMachine flat;
};
AppendixA::AppendixA() : impl_(std::make_unique<Impl>()) {}
AppendixA::~AppendixA() = default;

bool AppendixA::run(const Machine& machine, const Involution& involution) {
  FlatMachine& flat = impl_->flat;
  flat.rebuild(machine);
  ensure(flat.small, "flat_v2::appendix_a: weights above 62 bits");
  InvolutionCheck check;
  check.edge_image.resize(flat.edges());
  return images_by_merge(flat, involution, check) && decide_universal(flat, 0).universal;
}

}  // namespace footlab::automata::flat_v2
