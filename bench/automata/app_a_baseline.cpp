// The implementation of App. A (steps 1-4) and of conditions 1-2 of Def. 2.2.4 as they were
// before the flat layout (automata/flat_machine.hpp), kept verbatim, only as the baseline that
// bench_automata measures beside the current code: vectors of vectors, std::function weights,
// a hash index of the transitions.
#include "bench/automata/app_a_baseline.hpp"

#include <algorithm>
#include <functional>
#include <memory>

#include "support/error.hpp"

namespace footlab::automata::baseline {

namespace {
constexpr TransitionId kNoParent = static_cast<TransitionId>(-1);

// Adjacency in compressed-row form, built in one pass over the transitions: the BFS of steps
// 1-2 then reads contiguous arrays instead of chasing the machine's big integers.
struct Graph {
  std::vector<std::uint32_t> offset;                     // edges of q: [offset[q], offset[q+1])
  std::vector<std::pair<TransitionId, StateId>> edges;  // (transition, other end)
};
Graph compressed(const Machine& m, bool forward) {
  Graph g;
  g.offset.assign(m.state_count() + 1, 0);
  for (const Transition& t : m.transitions()) ++g.offset[(forward ? t.from : t.to) + 1];
  for (std::size_t q = 0; q < m.state_count(); ++q) g.offset[q + 1] += g.offset[q];
  g.edges.resize(m.transition_count());
  std::vector<std::uint32_t> fill(g.offset.begin(), g.offset.end() - 1);
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    g.edges[fill[forward ? tr.from : tr.to]++] = {t, forward ? tr.to : tr.from};
  }
  return g;
}
std::vector<char> reached(const Graph& g, StateId q0) {
  std::vector<char> seen(g.offset.size() - 1, 0);
  std::vector<StateId> queue{q0};
  seen[q0] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (std::uint32_t e = g.offset[queue[head]]; e < g.offset[queue[head] + 1]; ++e)
      if (!seen[g.edges[e].second]) seen[g.edges[e].second] = 1, queue.push_back(g.edges[e].second);
  return seen;
}

// One coordinate's weights, as steps 2-3 need them: the parity of every transition (one
// streaming pass), divisibility by the running gcd (machine integers when they fit), and
// the exact value, asked only where the gcd changes.
struct Coordinate {
  std::vector<std::uint8_t> odd;
  std::function<bool(TransitionId, const BigInt&)> divisible;  // by g > 0
  std::function<BigInt(TransitionId)> value;
};

// Step 2 on the doubled graph of Fig. A.1: vertices (q, parity), an edge of parity p goes from
// (q1, e) to (q2, e xor p). A closed walk at q0 of odd weight is a path (q0, 0) -> (q0, 1).
// (The thesis lists the odd edges as (q1^odd, q2^even) and (q1^even, q2^even); the second
// must be (q1^even, q2^odd).)
std::optional<Path> odd_cycle(const Machine& m, const Graph& out, const std::vector<char>& comp, StateId q0,
                              const Coordinate& w) {
  const std::size_t n = m.state_count();
  std::vector<TransitionId> parent(2 * n, kNoParent);
  std::vector<char> seen(2 * n, 0);
  std::vector<std::size_t> queue{2 * q0};
  seen[2 * q0] = 1;
  for (std::size_t head = 0; head < queue.size() && !seen[2 * q0 + 1]; ++head) {
    const std::size_t v = queue[head];
    const StateId q = v / 2;
    for (std::uint32_t e = out.offset[q]; e < out.offset[q + 1]; ++e) {
      const auto [t, to] = out.edges[e];
      if (!comp[to]) continue;
      const std::size_t u = 2 * to + ((v % 2) ^ w.odd[t]);
      if (seen[u]) continue;
      seen[u] = 1;
      parent[u] = t;
      queue.push_back(u);
    }
  }
  if (!seen[2 * q0 + 1]) return std::nullopt;
  Path path;
  std::size_t v = 2 * q0 + 1;
  do {
    const TransitionId t = parent[v];
    path.push_back(t);
    v = 2 * m.transition(t).from + ((v % 2) ^ w.odd[t]);
  } while (v != 2 * q0);
  std::reverse(path.begin(), path.end());
  return path;
}

// Step 3: gcd of the component's weights with Bezout coefficients, in one pass. The running
// gcd changes at most log2(max weight) + 1 times; only those steps get a coefficient, found
// by back substitution (coefficient of step k = u_k x prod_{j > k} s_j).
void gcd_with_bezout(const Machine& m, const std::vector<char>& comp, const Coordinate& w, CoordinateCertificate& c) {
  struct Step {
    TransitionId t;
    BigInt s, u;  // new gcd = s x old gcd + u x weight
  };
  std::vector<Step> steps;
  BigInt g = 0;
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    if (!comp[tr.from] || !comp[tr.to]) continue;
    if (sgn(g) != 0 && w.divisible(t, g)) continue;
    const BigInt value = w.value(t);
    if (sgn(value) == 0) continue;
    Step step{t, 0, 0};
    BigInt next;
    mpz_gcdext(next.get_mpz_t(), step.s.get_mpz_t(), step.u.get_mpz_t(), g.get_mpz_t(), value.get_mpz_t());
    g = next;
    steps.push_back(std::move(step));
  }
  c.gcd = g;
  c.bezout.clear();
  BigInt multiplier = 1;
  for (std::size_t k = steps.size(); k-- > 0;) {
    BigInt coefficient = multiplier * steps[k].u;
    if (sgn(coefficient) != 0) c.bezout.emplace_back(steps[k].t, std::move(coefficient));
    multiplier *= steps[k].s;
  }
  BigInt sum = 0;
  for (const auto& [t, a] : c.bezout) sum += a * w.value(t);
  ensure(sum == g, "gcd_with_bezout: the Bezout identity does not hold");
}

BigInt path_weight(const Path& p, const Coordinate& w) {
  BigInt s = 0;
  for (TransitionId t : p) s += w.value(t);
  return s;
}

// Steps 2-3 for one coordinate; UniversalStep::none when both pass.
UniversalStep coordinate_steps(const Machine& m, const Graph& out, const std::vector<char>& comp, StateId q0,
                               const Coordinate& w, bool second, CoordinateCertificate& c, std::string& reason) {
  const std::string counter = second ? "the sheared second counter y - a x" : "the first counter x";
  auto cycle = odd_cycle(m, out, comp, q0, w);
  if (!cycle) {
    reason = "no closed walk at " + m.state_name(q0) + " has an odd displacement in " + counter +
             " (step " + std::string(second ? "4" : "2") + ", doubled graph of Fig. A.1)";
    return second ? UniversalStep::no_odd_y : UniversalStep::no_odd_x;
  }
  c.odd_cycle = std::move(*cycle);
  c.odd_weight = path_weight(c.odd_cycle, w);
  gcd_with_bezout(m, comp, w, c);
  if (c.gcd != 1) {
    reason = "the gcd of the displacements in " + counter + " of the component of " + m.state_name(q0) + " is " +
             c.gcd.get_str() + ", not 1 (step " + std::string(second ? "4" : "3") + ")";
    return second ? UniversalStep::gcd_y : UniversalStep::gcd_x;
  }
  return UniversalStep::none;
}

// The weights as machine integers when all of them fit (the common case), for the fast paths.
struct SmallWeights {
  bool all_fit = true;
  std::vector<std::int64_t> dx, dy;
  explicit SmallWeights(const Machine& m) : dx(m.transition_count()), dy(m.transition_count()) {
    const BigInt limit = BigInt(1) << 62;
    for (TransitionId t = 0; t < m.transition_count() && all_fit; ++t) {
      const Transition& tr = m.transition(t);
      all_fit = tr.dx.fits_slong_p() && tr.dy.fits_slong_p() && abs(tr.dx) < limit && abs(tr.dy) < limit;
      if (all_fit) dx[t] = tr.dx.get_si(), dy[t] = tr.dy.get_si();
    }
  }
};
bool small_modulus(const BigInt& g) { return g.fits_slong_p() && g < (BigInt(1) << 62); }

Coordinate first_coordinate(const Machine& m, const SmallWeights& small) {
  Coordinate c;
  c.odd.resize(m.transition_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t)
    c.odd[t] = small.all_fit ? (small.dx[t] & 1) : mpz_odd_p(m.transition(t).dx.get_mpz_t()) != 0;
  c.divisible = [&m, &small](TransitionId t, const BigInt& g) {
    if (small.all_fit && small_modulus(g)) return small.dx[t] % g.get_si() == 0;
    return mpz_divisible_p(m.transition(t).dx.get_mpz_t(), g.get_mpz_t()) != 0;
  };
  c.value = [&m](TransitionId t) { return m.transition(t).dx; };
  return c;
}

// y - a x (step 4).
Coordinate sheared_coordinate(const Machine& m, const SmallWeights& small, const BigInt& a) {
  Coordinate c;
  const bool a_odd = mpz_odd_p(a.get_mpz_t()) != 0;
  c.odd.resize(m.transition_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const bool x_odd = small.all_fit ? (small.dx[t] & 1) : mpz_odd_p(m.transition(t).dx.get_mpz_t()) != 0;
    const bool y_odd = small.all_fit ? (small.dy[t] & 1) : mpz_odd_p(m.transition(t).dy.get_mpz_t()) != 0;
    c.odd[t] = y_odd ^ (a_odd && x_odd);
  }
  auto a_mod = std::make_shared<std::pair<std::int64_t, std::int64_t>>(0, 0);  // (g, a mod g)
  c.divisible = [&m, &small, a, a_mod](TransitionId t, const BigInt& g) {
    if (small.all_fit && small_modulus(g)) {
      const std::int64_t gs = g.get_si();
      if (a_mod->first != gs) {
        BigInt r;
        mpz_fdiv_r(r.get_mpz_t(), a.get_mpz_t(), g.get_mpz_t());
        *a_mod = {gs, r.get_si()};
      }
      const __int128 v = static_cast<__int128>(small.dy[t]) - static_cast<__int128>(a_mod->second) * small.dx[t];
      return v % gs == 0;
    }
    const BigInt v = m.transition(t).dy - a * m.transition(t).dx;
    return mpz_divisible_p(v.get_mpz_t(), g.get_mpz_t()) != 0;
  };
  c.value = [&m, a](TransitionId t) { return BigInt(m.transition(t).dy - a * m.transition(t).dx); };
  return c;
}
}  // namespace

UniversalResult decide_universal(const Machine& m, StateId q0) {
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
  const Graph out = compressed(m, true);
  // Step 1.
  const std::vector<char> forward = reached(out, q0);
  for (StateId q = 0; q < m.state_count(); ++q) {
    if (!forward[q]) {
      r.reason = "state " + m.state_name(q) + " is not reachable from " + m.state_name(q0) + " (step 1)";
      return finish(UniversalStep::unreachable_state);
    }
  }
  const std::vector<char> backward = reached(compressed(m, false), q0);
  r.in_component.assign(m.state_count(), 0);
  for (StateId q = 0; q < m.state_count(); ++q) {
    r.in_component[q] = forward[q] && backward[q];
    r.component_states += r.in_component[q];
  }
  for (const Transition& t : m.transitions()) r.component_transitions += r.in_component[t.from] && r.in_component[t.to];
  // Steps 2-3 on the first counter.
  const SmallWeights small(m);
  UniversalStep step = coordinate_steps(m, out, r.in_component, q0, first_coordinate(m, small), false, r.x, r.reason);
  if (step != UniversalStep::none) return finish(step);
  // Step 4: the closed walk O - k sum c_t D_t, D_t of displacement 2 d_t (proof of step 3),
  // has x-displacement 2k + 1 - 2k = 1 and y-displacement a.
  const BigInt k = (r.x.odd_weight - 1) / 2;  // exact: odd_weight is odd
  BigInt two_y = 0, odd_y = 0;
  for (const auto& [t, c] : r.x.bezout) two_y += 2 * c * m.transition(t).dy;
  for (TransitionId t : r.x.odd_cycle) odd_y += m.transition(t).dy;
  r.shear = odd_y - k * two_y;
  step = coordinate_steps(m, out, r.in_component, q0, sheared_coordinate(m, small, r.shear), true, r.y, r.reason);
  return finish(step);
}


bool check_involution(const Machine& m, const Involution& inv) {
  for (StateId q = 0; q < inv.size(); ++q)
    if (inv[q] >= m.state_count() || inv[inv[q]] != q) return false;
  const TransitionIndex index(m);
  std::vector<TransitionId> image(m.transition_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    auto u = index.find_negated(inv[tr.from], t, inv[tr.to]);
    if (!u) return false;
    image[t] = *u;
  }
  return true;
}

}  // namespace footlab::automata::baseline
