#include "automata/universal.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <limits>
#include <map>

#include "automata/witness_check.hpp"
#include "support/error.hpp"

namespace footlab::automata {

std::string to_string(UniversalStep s) {
  switch (s) {
    case UniversalStep::none: return "none";
    case UniversalStep::unreachable_state: return "unreachable-state";
    case UniversalStep::no_odd_x: return "no-odd-x";
    case UniversalStep::gcd_x: return "gcd-x";
    case UniversalStep::no_odd_y: return "no-odd-y";
    case UniversalStep::gcd_y: return "gcd-y";
  }
  return "?";
}

namespace {
constexpr TransitionId kNoParent = static_cast<TransitionId>(-1);

// Breadth-first search from q0 along (forward) or against (backward) the transitions that
// `usable` admits; parent[q] is the transition that reached q (towards q0 when backward).
struct Tree {
  std::vector<char> seen;
  std::vector<TransitionId> parent;
};
Tree bfs(const Machine& m, const std::vector<std::vector<TransitionId>>& adjacency, StateId q0, bool forward,
         const std::vector<char>* usable_states) {
  Tree tree{std::vector<char>(m.state_count(), 0), std::vector<TransitionId>(m.state_count(), kNoParent)};
  std::vector<StateId> queue{q0};
  tree.seen[q0] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const StateId q = queue[head];
    for (TransitionId t : adjacency[q]) {
      const Transition& tr = m.transition(t);
      const StateId next = forward ? tr.to : tr.from;
      if (tree.seen[next] || (usable_states && !(*usable_states)[next])) continue;
      tree.seen[next] = 1;
      tree.parent[next] = t;
      queue.push_back(next);
    }
  }
  return tree;
}

std::vector<std::vector<TransitionId>> incoming(const Machine& m) {
  std::vector<std::vector<TransitionId>> in(m.state_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t) in[m.transition(t).to].push_back(t);
  return in;
}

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
// (kRoot at the root, meaningless where seen is clear). Stops once (q0, odd) is reached, and
// with `every_state` once every state is reached too (in some parity), else at the end: what the
// search leaves unexplored cannot change either answer nor the tree path to (q0, odd). (The
// thesis lists the odd edges as (q1^odd, q2^even) and (q1^even, q2^even); the second must be
// (q1^even, q2^odd).)
struct DoubledSearch {
  std::vector<std::uint32_t> parent;
  Bits seen;
};
DoubledSearch doubled_search(const FlatMachine& f, StateId q0, const Coordinate& w, bool every_state) {
  DoubledSearch s{std::vector<std::uint32_t>(2 * f.states), Bits(2 * f.states)};
  std::size_t unseen_states = every_state ? f.states - 1 : 0;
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
      if (every_state && !s.seen.test(u ^ 1u)) --unseen_states;
    }
    if (unseen_states == 0 && s.seen.test(odd_root)) break;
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

// States reaching q0 (reverse adjacency); `into` counts the transitions into them. (When every
// state is reachable from q0, those states are q0's component, and every transition into one
// comes from one: `into` is then the number of transitions inside the component.) Stops once
// every state is reached: then every transition is counted.
Bits reaching(const FlatMachine& f, StateId q0, std::size_t& into) {
  into = 0;
  std::size_t unseen = f.states - 1;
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
    const std::uint32_t first = begin[queue[h]], end = begin[queue[h] + 1];
    into += end - first;
    for (std::uint32_t i = first; i < end; ++i)
      if (seen.set(from[i])) queue.push_back(from[i]), --unseen;
    if (unseen == 0) {
      into = f.edges();
      break;
    }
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
      const FlatMachine& f = w_.f;
      const __int128 v = w_.sheared ? static_cast<__int128>(f.dy(e)) - static_cast<__int128>(a_mod_) * f.dx(e)
                                    : static_cast<__int128>(f.dx(e));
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

UniversalResult decide_universal(const Machine& m, StateId q0) { return decide_universal(FlatMachine(m), q0); }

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
  // Step 1 and step 2 for x in one search: the doubled graph's search from (q0, even), run
  // until it has reached (q0, odd) and every state (in some parity), or to the end, reaches
  // (q, some parity) for every state q reachable from q0. A closed walk at q0 stays inside q0's
  // component, so the odd cycle needs no restriction to it.
  const Coordinate x{f, false, 0, false};
  const DoubledSearch search_x = doubled_search(f, q0, x, true);
  for (StateId q = 0; q < f.states; ++q) {
    if (!search_x.seen.test(2 * q) && !search_x.seen.test(2 * q + 1)) {
      r.reason = "state " + m.state_name(q) + " is not reachable from " + m.state_name(q0) + " (step 1)";
      return finish(UniversalStep::unreachable_state);
    }
  }
  // Every state is reachable: the component is what reaches q0.
  const Bits component = reaching(f, q0, r.component_transitions);
  r.in_component.resize(f.states);
  for (StateId q = 0; q < f.states; ++q) r.component_states += r.in_component[q] = component.test(q);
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
  step = coordinate_steps(y, doubled_search(f, q0, y, false), true, r.y);
  return finish(step);
}

support::Json universal_result_to_json(const Machine& m, const UniversalResult& r) {
  support::Json j;
  j["universal"] = r.universal;
  j["reason"] = r.reason;
  j["failed_step"] = to_string(r.failed_step);
  j["from"] = m.state_name(r.source);
  j["component"] = {{"states", r.component_states}, {"transitions", r.component_transitions}};
  auto coordinate = [&](const CoordinateCertificate& c) {
    support::Json b = support::Json::array();
    for (const auto& [t, a] : c.bezout) {
      const Transition& tr = m.transition(t);
      b.push_back({{"transition", {m.state_name(tr.from), tr.dx.get_str(), tr.dy.get_str(), m.state_name(tr.to)}},
                   {"coefficient", a.get_str()}});
    }
    return support::Json{{"odd_cycle_length", c.odd_cycle.size()},
                         {"odd_weight", c.odd_weight.get_str()},
                         {"gcd", c.gcd.get_str()},
                         {"bezout", std::move(b)}};
  };
  if (r.failed_step != UniversalStep::unreachable_state) j["x"] = coordinate(r.x);
  if (r.failed_step == UniversalStep::none || r.failed_step == UniversalStep::no_odd_y ||
      r.failed_step == UniversalStep::gcd_y) {
    j["shear"] = r.shear.get_str();
    j["y"] = coordinate(r.y);
  }
  j["seconds"] = r.seconds;
  return j;
}

namespace {
// The closed walks at q0 of the proof of Appendix A, built from the U-turn paths and kept
// compressed (automata/witness.hpp): a U-turn path may have more transitions than memory.
class Generators {
 public:
  Generators(const Machine& m, const UniversalResult& r, UturnPaths& uturn) : m_(m), r_(r), uturn_(uturn) {
    const auto out = m.outgoing();
    const auto in = incoming(m);
    to_ = bfs(m, out, r.source, true, &r.in_component);
    from_ = bfs(m, in, r.source, false, &r.in_component);
  }
  // q0 -> q inside the component (M of step 3), from the forward tree.
  Path path_to(StateId q) const {
    Path p;
    for (StateId at = q; at != r_.source; at = m_.transition(to_.parent[at]).from) p.push_back(to_.parent[at]);
    std::reverse(p.begin(), p.end());
    return p;
  }
  // q -> q0 inside the component (N of step 3), from the backward tree.
  Path path_from(StateId q) const {
    Path p;
    for (StateId at = q; at != r_.source; at = m_.transition(from_.parent[at]).to) p.push_back(from_.parent[at]);
    return p;
  }
  // D_t = M t N U(q0) M^T U(q^T) t U(q') N^T U(q0^T): displacement 2 d_t (step 3).
  Witness doubled(TransitionId t) {
    const Transition& tr = m_.transition(t);
    const Involution& inv = uturn_.involution();
    Path first = path_to(tr.from);
    const Path M = first, N = path_from(tr.to);
    first.push_back(t);
    append(first, N);
    Witness d = witness_of_walk(std::move(first));                 // M t N
    append(d, uturn_.at(r_.source));                                // U(q0)
    append(d, witness_of_walk(involute(M, uturn_.image())));        // M^T
    append(d, uturn_.at(inv[tr.from]));                             // U(q^T)
    append(d, witness_of_walk({t}));                                // t
    append(d, uturn_.at(tr.to));                                    // U(q')
    append(d, witness_of_walk(involute(N, uturn_.image())));        // N^T
    append(d, uturn_.at(inv[r_.source]));                           // U(q0^T)
    return d;
  }
  // U(q0) C^T U(q0^T): the closed walk of displacement -d(C).
  Witness negated(const Witness& cycle) {
    Witness n = uturn_.at(r_.source);
    append(n, involute(cycle, uturn_.image()));
    append(n, uturn_.at(uturn_.involution()[r_.source]));
    return n;
  }

 private:
  const Machine& m_;
  const UniversalResult& r_;
  UturnPaths& uturn_;
  Tree to_, from_;
};
}  // namespace

Witness universal_witness(const Machine& m, const UniversalResult& r, UturnPaths& uturn, const Configuration& target) {
  ensure(r.universal, "universal_witness: the machine is not universal from its source");
  Generators gen(m, r, uturn);
  const Tree reach_all = bfs(m, m.outgoing(), r.source, true, nullptr);
  Path to_target;
  for (StateId at = target.state; at != r.source; at = m.transition(reach_all.parent[at]).from)
    to_target.push_back(reach_all.parent[at]);
  std::reverse(to_target.begin(), to_target.end());
  BigInt X = target.x, Y = target.y;
  for (TransitionId t : to_target) X -= m.transition(t).dx, Y -= m.transition(t).dy;
  // Generators of the group of closed-walk displacements at q0, in sheared coordinates
  // (x, y - a x): G1 = O - k sum c_t D_t -> (1, 0), G2 = O' - l sum e_t D_t -> (b, 1).
  const BigInt k = (r.x.odd_weight - 1) / 2;
  const BigInt l = (r.y.odd_weight - 1) / 2;
  BigInt b = 0;
  for (TransitionId t : r.y.odd_cycle) b += m.transition(t).dx;
  for (const auto& [t, e] : r.y.bezout) b -= 2 * l * e * m.transition(t).dx;
  const BigInt beta = Y - r.shear * X;
  const BigInt alpha = X - beta * b;
  std::map<TransitionId, BigInt> doubled;
  for (const auto& [t, c] : r.x.bezout) doubled[t] -= alpha * k * c;
  for (const auto& [t, e] : r.y.bezout) doubled[t] -= beta * l * e;
  // The closed walks at q0, each repeated |count| times (negated first when count < 0),
  // concatenated, then the walk q0 -> target.
  Witness w;
  auto add = [&](const Witness& cycle, const BigInt& count) {
    if (sgn(count) == 0) return;
    append(w, sgn(count) > 0 ? repeat(cycle, count) : repeat(gen.negated(cycle), -count));
  };
  add(witness_of_walk(r.x.odd_cycle), alpha);
  add(witness_of_walk(r.y.odd_cycle), beta);
  for (const auto& [t, count] : doubled) add(gen.doubled(t), count);
  append(w, witness_of_walk(std::move(to_target)));
  const WitnessCheck check = check_witness(m, Configuration{r.source, 0, 0}, target, w);
  ensure(check.ok, [&] { return "universal_witness: the witness does not replay: " + check.failure; });
  return w;
}

}  // namespace footlab::automata
