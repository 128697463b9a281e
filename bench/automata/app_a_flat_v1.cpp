// The flat-layout implementation of App. A and of conditions 1-2 as it was before the
// two-level layout (commit 855f5b7: LSD radix sort by state in 11-bit digits plus a copy into
// the flat arrays, a byte of parity per edge, conditions 1-2 state by state), frozen here as the
// second baseline of bench_automata. Not used by footlab itself.
#include "bench/automata/app_a_flat_v1.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>

#include "support/error.hpp"

namespace footlab::automata::flat_v1 {

namespace {
bool fits_62_bits(const BigInt& v) {
  // |v| < 2^62: at most one limb, below 2^62 (GMP limbs are 64 bits here).
  const mpz_srcptr z = v.get_mpz_t();
  return mpz_size(z) == 0 || (mpz_size(z) == 1 && mpz_getlimbn(z, 0) < (mp_limb_t(1) << 62));
}
template <class Record, class Key>
void sort_by_state(std::vector<Record>& records, std::size_t states, Key key) {
  unsigned bits = 1;
  while ((std::size_t(1) << bits) < states) ++bits;
  const unsigned passes = (bits + 10) / 11, digit = (bits + passes - 1) / passes;
  const std::uint32_t mask = (std::uint32_t(1) << digit) - 1;
  std::vector<Record> buffer(records.size());
  std::vector<std::uint32_t> next(std::size_t(1) << digit);
  for (unsigned pass = 0, shift = 0; pass < passes; ++pass, shift += digit) {
    std::fill(next.begin(), next.end(), 0);
    for (const Record& r : records) ++next[(key(r) >> shift) & mask];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : next) sum += std::exchange(c, sum);
    for (const Record& r : records) buffer[next[(key(r) >> shift) & mask]++] = r;
    records.swap(buffer);
  }
}

struct OutRecord {
  std::uint32_t from, to, id;
  std::uint8_t parity;
  std::int64_t dx, dy;
};
struct InRecord {
  std::uint32_t to, from;
};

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

FlatMachine::FlatMachine(const Machine& m) : machine(&m), states(m.state_count()) {
  const auto& ts = m.transitions();
  const std::size_t n = ts.size();
  ensure(n < std::numeric_limits<std::uint32_t>::max() && states < (std::size_t(1) << 30),
         "FlatMachine: more than 2^32 transitions or 2^30 states");
  // One pass over the machine (the only one that follows GMP's limb pointers), in transition
  // order; then the edges sorted by source (and, for the reverse adjacency, by target).
  std::vector<OutRecord> out(n);
  std::vector<InRecord> in(n);
  out_begin.assign(states + 1, 0);
  in_begin.assign(states + 1, 0);
  for (std::size_t t = 0; t < n; ++t) {
    const Transition& tr = ts[t];
    const mpz_srcptr x = tr.dx.get_mpz_t(), y = tr.dy.get_mpz_t();
    OutRecord& r = out[t];
    r.from = static_cast<std::uint32_t>(tr.from);
    r.to = static_cast<std::uint32_t>(tr.to);
    r.id = static_cast<std::uint32_t>(t);
    r.parity = static_cast<std::uint8_t>(mpz_odd_p(x) | (mpz_odd_p(y) << 1));
    small = small && fits_62_bits(tr.dx) && fits_62_bits(tr.dy);
    r.dx = small ? mpz_get_si(x) : 0;
    r.dy = small ? mpz_get_si(y) : 0;
    in[t] = InRecord{r.to, r.from};
    ++out_begin[tr.from + 1];
    ++in_begin[tr.to + 1];
  }
  for (std::size_t q = 0; q < states; ++q) {
    out_begin[q + 1] += out_begin[q];
    in_begin[q + 1] += in_begin[q];
  }
  sort_by_state(out, states, [](const OutRecord& r) { return r.from; });
  sort_by_state(in, states, [](const InRecord& r) { return r.to; });
  to.resize(n);
  id.resize(n);
  parity.resize(n);
  in_from.resize(n);
  if (small) {
    dx.resize(n);
    dy.resize(n);
  }
  for (std::size_t e = 0; e < n; ++e) {
    to[e] = out[e].to;
    id[e] = out[e].id;
    parity[e] = out[e].parity;
    in_from[e] = in[e].from;
  }
  if (small)
    for (std::size_t e = 0; e < n; ++e) {
      dx[e] = out[e].dx;
      dy[e] = out[e].dy;
    }
}

StateId FlatMachine::from(std::uint32_t edge) const {
  return static_cast<StateId>(std::upper_bound(out_begin.begin(), out_begin.end(), edge) - out_begin.begin() - 1);
}

BigInt FlatMachine::weight_x(std::uint32_t e) const {
  return small ? BigInt(static_cast<long>(dx[e])) : machine->transition(id[e]).dx;
}

BigInt FlatMachine::weight_y(std::uint32_t e) const {
  return small ? BigInt(static_cast<long>(dy[e])) : machine->transition(id[e]).dy;
}

constexpr std::uint32_t kUnseen = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kRoot = kUnseen - 1;

// One coordinate of steps 2-3: the first counter x, or the sheared second counter y - a x of
// step 4. Parities come from the flat bits, weights from the flat arrays (machine integers)
// when they fit, exact big integers otherwise.
struct Coordinate {
  const FlatMachine& f;
  bool sheared = false;
  BigInt a;  // the shear (sheared only)
  bool a_odd = false;

  unsigned odd(std::uint32_t e) const {
    const unsigned p = f.parity[e];
    return sheared ? ((p >> 1) ^ (a_odd & p)) & 1u : p & 1u;
  }
  BigInt value(std::uint32_t e) const {
    if (!sheared) return f.weight_x(e);
    return f.weight_y(e) - a * f.weight_x(e);
  }
};

// Breadth-first search on the doubled graph of Fig. A.1 from (q0, even): vertex 2q + parity,
// an edge of parity p goes from (q1, e) to (q2, e xor p). parent[v] is the edge that reached v
// (kRoot at the root, kUnseen if not reached). Stops once (q0, odd) is reached if asked.
// (The thesis lists the odd edges as (q1^odd, q2^even) and (q1^even, q2^even); the second
// must be (q1^even, q2^odd).)
std::vector<std::uint32_t> doubled_search(const FlatMachine& f, StateId q0, const Coordinate& w, bool stop_at_odd) {
  std::vector<std::uint32_t> parent(2 * f.states, kUnseen), queue;
  std::vector<std::uint64_t> seen((2 * f.states + 63) / 64, 0);  // a bit per vertex: stays in the caches
  queue.reserve(2 * f.states);
  const std::uint32_t root = static_cast<std::uint32_t>(2 * q0), odd_root = root + 1;
  parent[root] = kRoot;
  seen[root / 64] |= std::uint64_t(1) << (root % 64);
  queue.push_back(root);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t v = queue[head], q = v >> 1, side = v & 1u;
    for (std::uint32_t e = f.out_begin[q], end = f.out_begin[q + 1]; e < end; ++e) {
      const std::uint32_t u = 2 * f.to[e] + (side ^ w.odd(e));
      const std::uint64_t bit = std::uint64_t(1) << (u % 64);
      if (seen[u / 64] & bit) continue;
      seen[u / 64] |= bit;
      parent[u] = e;
      queue.push_back(u);
    }
    if (stop_at_odd && (seen[odd_root / 64] >> (odd_root % 64) & 1)) break;
  }
  return parent;
}

// The closed walk at q0 of odd weight that the search found: the tree path (q0, 0) -> (q0, 1).
Path odd_cycle(const FlatMachine& f, const std::vector<std::uint32_t>& parent, StateId q0, const Coordinate& w) {
  Path path;
  for (std::uint32_t v = static_cast<std::uint32_t>(2 * q0 + 1); parent[v] != kRoot;) {
    const std::uint32_t e = parent[v];
    path.push_back(f.id[e]);
    v = static_cast<std::uint32_t>(2 * f.from(e)) + ((v & 1u) ^ w.odd(e));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// States reaching q0 (reverse adjacency).
std::vector<char> reaching(const FlatMachine& f, StateId q0) {
  std::vector<char> seen(f.states, 0);
  std::vector<std::uint32_t> queue;
  queue.reserve(f.states);
  seen[q0] = 1;
  queue.push_back(static_cast<std::uint32_t>(q0));
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (std::uint32_t i = f.in_begin[queue[head]], end = f.in_begin[queue[head] + 1]; i < end; ++i)
      if (!seen[f.in_from[i]]) seen[f.in_from[i]] = 1, queue.push_back(f.in_from[i]);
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
      const __int128 v = w_.sheared ? static_cast<__int128>(w_.f.dy[e]) - static_cast<__int128>(a_mod_) * w_.f.dx[e]
                                    : static_cast<__int128>(w_.f.dx[e]);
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

std::size_t edges_inside(const FlatMachine& f, const std::vector<char>& comp) {
  std::size_t inside = 0;
  for (std::size_t q = 0; q < f.states; ++q)
    if (comp[q])
      for (std::uint32_t e = f.out_begin[q], end = f.out_begin[q + 1]; e < end; ++e) inside += comp[f.to[e]];
  return inside;
}

// Step 3: gcd of the component's weights with Bezout coefficients, in one pass over the edges
// inside the component. The running gcd changes at most log2(max weight) + 1 times; only those
// steps get a coefficient, found by back substitution (coefficient of step k =
// u_k x prod_{j > k} s_j). Once the gcd is 1 it cannot change: the pass stops there.
void gcd_with_bezout(const FlatMachine& f, const std::vector<char>& comp, const Coordinate& w, CoordinateCertificate& c) {
  struct Step {
    TransitionId t;
    BigInt s, u, value;  // new gcd = s x old gcd + u x value
  };
  std::vector<Step> steps;
  BigInt g = 0;
  Divisibility divisibility(w);
  for (std::size_t q = 0; q < f.states && g != 1; ++q) {
    if (!comp[q]) continue;
    for (std::uint32_t e = f.out_begin[q], end = f.out_begin[q + 1]; e < end && g != 1; ++e) {
      if (!comp[f.to[e]]) continue;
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

// Condition 2, state by state (conditions 1 and the 62-bit weights are taken for granted).
bool images_by_merge(const FlatMachine& f, const Involution& inv, std::vector<std::uint32_t>& edge_image) {
  constexpr std::uint32_t kDirect = 32;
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
  for (StateId q = 0; q < f.states; ++q) {
    const StateId p = inv[q];
    const std::uint32_t q0 = f.out_begin[q], q1 = f.out_begin[q + 1], p0 = f.out_begin[p], p1 = f.out_begin[p + 1];
    if (q1 - q0 <= kDirect && p1 - p0 <= kDirect) {
      for (std::uint32_t e = q0; e < q1; ++e) {
        const std::uint32_t to = static_cast<std::uint32_t>(inv[f.to[e]]);
        const std::int64_t dx = -f.dx[e], dy = -f.dy[e];
        std::uint32_t u = p0;
        while (u < p1 && !(f.to[u] == to && f.dx[u] == dx && f.dy[u] == dy)) ++u;
        if (u == p1) {
          return false;
        }
        edge_image[e] = u;
      }
      continue;
    }
    images.clear();
    edges.clear();
    for (std::uint32_t e = q0; e < q1; ++e)
      images.push_back(Key{static_cast<std::uint32_t>(inv[f.to[e]]), -f.dx[e], -f.dy[e], e});
    for (std::uint32_t e = p0; e < p1; ++e) edges.push_back(Key{f.to[e], f.dx[e], f.dy[e], e});
    std::sort(images.begin(), images.end(), before);
    std::sort(edges.begin(), edges.end(), before_or_first);
    std::size_t j = 0;
    for (const Key& image : images) {
      while (j < edges.size() && before(edges[j], image)) ++j;
      if (j == edges.size() || before(image, edges[j])) {
        return false;
      }
      edge_image[image.edge] = edges[j].edge;
    }
  }
  return true;
}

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
  const std::vector<std::uint32_t> parent_x = doubled_search(f, q0, x, false);
  for (StateId q = 0; q < f.states; ++q) {
    if (parent_x[2 * q] == kUnseen && parent_x[2 * q + 1] == kUnseen) {
      r.reason = "state " + m.state_name(q) + " is not reachable from " + m.state_name(q0) + " (step 1)";
      return finish(UniversalStep::unreachable_state);
    }
  }
  r.in_component = reaching(f, q0);  // every state is reachable: the component is what reaches q0
  for (char c : r.in_component) r.component_states += c;
  r.component_transitions = edges_inside(f, r.in_component);
  // Steps 2-3 for one coordinate; UniversalStep::none when both pass.
  auto coordinate_steps = [&](const Coordinate& w, const std::vector<std::uint32_t>& parent, bool second,
                              CoordinateCertificate& c) {
    const std::string counter = second ? "the sheared second counter y - a x" : "the first counter x";
    if (parent[2 * q0 + 1] == kUnseen) {
      r.reason = "no closed walk at " + m.state_name(q0) + " has an odd displacement in " + counter + " (step " +
                 std::string(second ? "4" : "2") + ", doubled graph of Fig. A.1)";
      return second ? UniversalStep::no_odd_y : UniversalStep::no_odd_x;
    }
    c.odd_cycle = odd_cycle(f, parent, q0, w);
    c.odd_weight = path_weight(m, c.odd_cycle, w);
    gcd_with_bezout(f, r.in_component, w, c);
    if (c.gcd != 1) {
      r.reason = "the gcd of the displacements in " + counter + " of the component of " + m.state_name(q0) + " is " +
                 c.gcd.get_str() + ", not 1 (step " + std::string(second ? "4" : "3") + ")";
      return second ? UniversalStep::gcd_y : UniversalStep::gcd_x;
    }
    return UniversalStep::none;
  };
  UniversalStep step = coordinate_steps(x, parent_x, false, r.x);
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

bool appendix_a(const Machine& machine, const Involution& involution) {
  const FlatMachine flat(machine);
  ensure(flat.small, "flat_v1::appendix_a: weights above 62 bits");
  std::vector<std::uint32_t> edge_image(flat.edges());
  return images_by_merge(flat, involution, edge_image) && decide_universal(flat, 0).universal;
}

}  // namespace footlab::automata::flat_v1
