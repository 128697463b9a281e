#include "automata/lattice_reach.hpp"

#include <algorithm>
#include <deque>
#include <map>

#include "support/error.hpp"

namespace footlab::automata {

namespace {

struct Vec {
  BigInt x, y;
};
Vec operator+(const Vec& a, const Vec& b) { return {a.x + b.x, a.y + b.y}; }
Vec operator-(const Vec& a, const Vec& b) { return {a.x - b.x, a.y - b.y}; }
BigInt cross(const Vec& a, const Vec& b) { return a.x * b.y - a.y * b.x; }
bool is_zero(const Vec& a) { return a.x == 0 && a.y == 0; }

using Coeffs = std::map<std::size_t, BigInt>;  // generator index -> integer coefficient

void add_scaled(Coeffs& into, const Coeffs& from, const BigInt& k) {
  if (k == 0) return;
  for (const auto& [g, c] : from) {
    BigInt& slot = into[g];
    slot += k * c;
    if (slot == 0) into.erase(g);
  }
}

// BFS tree over the transitions inside `in_scc`, from the source (forward) or to it (backward):
// via[v] = the tree transition at v, disp[v] = displacement of the tree path source->v (or v->source).
struct Tree {
  std::vector<long> via;
  std::vector<Vec> disp;
};

Tree bfs_tree(const Machine& m, StateId root, const std::vector<char>& in_scc, bool forward) {
  Tree tr{std::vector<long>(m.state_count(), -1), std::vector<Vec>(m.state_count())};
  std::vector<std::vector<TransitionId>> adj(m.state_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& e = m.transition(t);
    if (in_scc[e.from] && in_scc[e.to]) adj[forward ? e.from : e.to].push_back(t);
  }
  std::vector<char> seen(m.state_count(), 0);
  std::deque<StateId> queue{root};
  seen[root] = 1;
  while (!queue.empty()) {
    const StateId q = queue.front();
    queue.pop_front();
    for (TransitionId t : adj[q]) {
      const Transition& e = m.transition(t);
      const StateId r = forward ? e.to : e.from;
      if (seen[r]) continue;
      seen[r] = 1;
      tr.via[r] = static_cast<long>(t);
      tr.disp[r] = tr.disp[q] + Vec{e.dx, e.dy};
      queue.push_back(r);
    }
  }
  return tr;
}

std::vector<TransitionId> out_path(const Machine& m, const Tree& out, StateId root, StateId v) {
  std::vector<TransitionId> p;
  for (StateId q = v; q != root; q = m.transition(static_cast<TransitionId>(out.via[q])).from)
    p.push_back(static_cast<TransitionId>(out.via[q]));
  std::reverse(p.begin(), p.end());
  return p;
}

std::vector<TransitionId> in_path(const Machine& m, const Tree& in, StateId root, StateId v) {
  std::vector<TransitionId> p;
  for (StateId q = v; q != root; q = m.transition(static_cast<TransitionId>(in.via[q])).to)
    p.push_back(static_cast<TransitionId>(in.via[q]));
  return p;
}

// Half-plane order of directions, for sorting vectors by angle exactly.
int half(const Vec& v) { return (v.y > 0 || (v.y == 0 && v.x > 0)) ? 0 : 1; }
bool angle_less(const Vec& a, const Vec& b) {
  const int ha = half(a), hb = half(b);
  if (ha != hb) return ha < hb;
  return cross(a, b) > 0;
}

// A 2-D lattice basis in Hermite form: b1 = (p, q), b2 = (0, r), with coefficient maps.
struct Basis {
  std::optional<Vec> b1, b2;
  Coeffs c1, c2;
  void add(const Vec& v, const Coeffs& cv) {
    Vec rest = v;
    Coeffs crest = cv;
    if (rest.x != 0) {
      if (!b1) {
        b1 = rest, c1 = crest;
        return;
      }
      BigInt g, s, t;
      mpz_gcdext(g.get_mpz_t(), s.get_mpz_t(), t.get_mpz_t(), b1->x.get_mpz_t(), rest.x.get_mpz_t());
      const BigInt a = b1->x / g, b = rest.x / g;
      if (b1->x == g || b1->x == -g) {  // v's x is a multiple of p: reduce, no change of b1
        const BigInt k = rest.x / b1->x;
        rest = rest - Vec{k * b1->x, k * b1->y};
        add_scaled(crest, c1, -k);
      } else {
        const Vec nb1{s * b1->x + t * rest.x, s * b1->y + t * rest.y};
        Coeffs nc1;
        add_scaled(nc1, c1, s);
        add_scaled(nc1, crest, t);
        // (b x old_b1 - a x v) has x = 0 and, with nb1, spans what old_b1 and v did.
        const Vec r{b * b1->x - a * rest.x, b * b1->y - a * rest.y};
        Coeffs cr;
        add_scaled(cr, c1, b);
        add_scaled(cr, crest, -a);
        b1 = nb1, c1 = std::move(nc1);
        rest = r, crest = std::move(cr);
      }
    }
    if (rest.y == 0) return;
    if (!b2) {
      b2 = rest, c2 = crest;
      return;
    }
    BigInt g, s, t;
    mpz_gcdext(g.get_mpz_t(), s.get_mpz_t(), t.get_mpz_t(), b2->y.get_mpz_t(), rest.y.get_mpz_t());
    if (b2->y == g || b2->y == -g) return;  // already in the lattice
    Coeffs nc2;
    add_scaled(nc2, c2, s);
    add_scaled(nc2, crest, t);
    b2 = Vec{0, g}, c2 = std::move(nc2);
  }
};

}  // namespace

std::optional<LatticeDecision> reach_by_lattice(const Machine& m, const Configuration& source,
                                                const Configuration& target) {
  const StateId root = source.state;
  // The strongly connected component of the source.
  std::vector<char> all(m.state_count(), 1);
  const Tree fwd0 = bfs_tree(m, root, all, true), bwd0 = bfs_tree(m, root, all, false);
  std::vector<char> in_scc(m.state_count(), 0);
  for (StateId q = 0; q < m.state_count(); ++q)
    in_scc[q] = (q == root || fwd0.via[q] >= 0) && (q == root || bwd0.via[q] >= 0);
  if (!in_scc[target.state]) return std::nullopt;
  const Tree out = bfs_tree(m, root, in_scc, true), in = bfs_tree(m, root, in_scc, false);

  // Generators: index t < |T| is C_t, index |T| + v is R_v.
  const size_t nt = m.transition_count();
  std::vector<Vec> gen;
  std::vector<size_t> gen_id;
  for (TransitionId t = 0; t < nt; ++t) {
    const Transition& e = m.transition(t);
    if (!in_scc[e.from] || !in_scc[e.to]) continue;
    gen.push_back(out.disp[e.from] + Vec{e.dx, e.dy} + in.disp[e.to]);
    gen_id.push_back(t);
  }
  for (StateId v = 0; v < m.state_count(); ++v)
    if (in_scc[v] && v != root) {
      gen.push_back(out.disp[v] + in.disp[v]);
      gen_id.push_back(nt + v);
    }

  // Positive spanning, decided exactly: sort the non-zero displacements by angle and walk
  // around the circle, always jumping to the farthest direction strictly less than pi ahead.
  // The walk closes iff no angular gap reaches pi; the chain it leaves has consecutive angles
  // in (0, pi), so the cones of its consecutive pairs cover the plane.
  std::vector<size_t> sorted;
  for (size_t i = 0; i < gen.size(); ++i)
    if (!is_zero(gen[i])) sorted.push_back(i);
  if (sorted.size() < 3) return std::nullopt;
  std::sort(sorted.begin(), sorted.end(), [&](size_t a, size_t b) { return angle_less(gen[a], gen[b]); });
  const size_t k = sorted.size();
  auto ahead = [&](size_t i, size_t j) { return cross(gen[sorted[i]], gen[sorted[j]]) > 0; };
  auto same_direction = [&](size_t i, size_t j) {
    const Vec &a = gen[sorted[i]], &b = gen[sorted[j]];
    return cross(a, b) == 0 && a.x * b.x + a.y * b.y > 0;
  };
  std::vector<size_t> chain{sorted[0]};
  for (size_t cur = 0;;) {
    size_t best = cur;
    bool closes = false;
    for (size_t step = 1; step <= k; ++step) {
      const size_t j = (cur + step) % k;
      if (j == 0) {
        closes = ahead(cur, 0);
        break;
      }
      if (ahead(cur, j)) best = j;
      else if (!same_direction(cur, j)) break;
    }
    if (closes) break;
    if (best == cur || chain.size() > k) return std::nullopt;  // a gap of pi or more
    chain.push_back(sorted[best]);
    cur = best;
  }
  const size_t hk = chain.size();
  if (hk < 3) return std::nullopt;
  // -v as a non-negative combination of two consecutive chain vectors: D (-v) = A h_j + B h_{j+1}.
  struct Dependency {
    size_t j;
    BigInt d, a, b;  // d v + a h_j + b h_{j+1} = 0, d > 0, a, b >= 0
  };
  auto dependency = [&](const Vec& v) {
    const Vec neg{-v.x, -v.y};
    for (size_t j = 0; j < hk; ++j) {
      const Vec& h1 = gen[chain[j]];
      const Vec& h2 = gen[chain[(j + 1) % hk]];
      if (cross(h1, neg) >= 0 && cross(neg, h2) >= 0) {
        const BigInt det = cross(h1, h2);  // > 0
        return Dependency{j, det, cross(neg, h2), cross(h1, neg)};
      }
    }
    throw InternalError("reach_by_lattice: a direction outside the chain's cones");
  };

  // Lattice of closed-walk displacements through the root.
  Basis basis;
  for (size_t i = 0; i < gen.size(); ++i) basis.add(gen[i], Coeffs{{i, 1}});
  ensure(basis.b1 && basis.b2, "reach_by_lattice: positively spanning generators of rank < 2");
  const Vec delta{target.x - source.x, target.y - source.y};
  const std::vector<TransitionId> p0 = out_path(m, out, root, target.state);
  const Vec gamma = delta - out.disp[target.state];
  const BigInt p = basis.b1->x, q = basis.b1->y, r = basis.b2->y;

  LatticeDecision decision;
  if (!mpz_divisible_p(gamma.x.get_mpz_t(), p.get_mpz_t()) ||
      !mpz_divisible_p(BigInt(gamma.y - (gamma.x / p) * q).get_mpz_t(), r.get_mpz_t())) {
    // gamma is not in L: a functional vanishing on L but not on gamma, and its potential.
    UnreachabilityCertificate cert;
    if (!mpz_divisible_p(gamma.x.get_mpz_t(), p.get_mpz_t())) cert.alpha = 1, cert.beta = 0, cert.modulus = abs(p);
    else cert.alpha = -q, cert.beta = p, cert.modulus = abs(p * r);
    cert.potential.resize(m.state_count());
    for (StateId v = 0; v < m.state_count(); ++v) {
      if (!in_scc[v]) continue;
      BigInt phi = (cert.alpha * out.disp[v].x + cert.beta * out.disp[v].y) % cert.modulus;
      if (phi < 0) phi += cert.modulus;
      cert.potential[v] = phi;
    }
    if (cert.modulus < 2) return std::nullopt;  // cannot happen for gamma outside L; stay safe
    decision.certificate = std::move(cert);
    return decision;
  }
  // gamma = k1 b1 + k2 b2, then make every coefficient non-negative with the dependencies.
  const BigInt k1 = gamma.x / p;
  const BigInt k2 = (gamma.y - k1 * q) / r;
  Coeffs a;
  add_scaled(a, basis.c1, k1);
  add_scaled(a, basis.c2, k2);
  std::vector<char> in_chain(gen.size(), 0);
  for (size_t h : chain) in_chain[h] = 1;
  const std::vector<std::pair<size_t, BigInt>> negatives = [&] {
    std::vector<std::pair<size_t, BigInt>> v;
    for (const auto& [g, c] : a)
      if (c < 0 && !in_chain[g]) v.emplace_back(g, c);
    return v;
  }();
  for (const auto& [g, c] : negatives) {
    const Dependency dep = dependency(gen[g]);
    const BigInt times = (-c + dep.d - 1) / dep.d;  // ceil(-c / d)
    add_scaled(a, Coeffs{{g, dep.d}}, times);
    add_scaled(a, Coeffs{{chain[dep.j], dep.a}}, times);
    add_scaled(a, Coeffs{{chain[(dep.j + 1) % hk], dep.b}}, times);
  }
  // A strictly positive dependency mu on the chain: the sum of each element's own dependency.
  Coeffs mu;
  for (size_t i = 0; i < hk; ++i) {
    const Dependency dep = dependency(gen[chain[i]]);
    add_scaled(mu, Coeffs{{chain[i], dep.d}}, 1);
    add_scaled(mu, Coeffs{{chain[dep.j], dep.a}}, 1);
    add_scaled(mu, Coeffs{{chain[(dep.j + 1) % hk], dep.b}}, 1);
  }
  BigInt lift = 0;
  for (size_t h : chain) {
    auto it = a.find(h);
    if (it != a.end() && it->second < 0) {
      const BigInt need = (-it->second + mu.at(h) - 1) / mu.at(h);
      lift = std::max(lift, need);
    }
  }
  add_scaled(a, mu, lift);

  Witness w;
  w.walk = p0;
  for (const auto& [g, c] : a) {
    if (c == 0) continue;
    ensure(c > 0, "reach_by_lattice: a negative count survived");
    const size_t id = gen_id[g];
    std::vector<TransitionId> walk;
    if (id < nt) {
      const Transition& e = m.transition(id);
      walk = out_path(m, out, root, e.from);
      walk.push_back(id);
      const auto back = in_path(m, in, root, e.to);
      walk.insert(walk.end(), back.begin(), back.end());
    } else {
      const StateId v = id - nt;
      walk = out_path(m, out, root, v);
      const auto back = in_path(m, in, root, v);
      walk.insert(walk.end(), back.begin(), back.end());
    }
    w.cycles.push_back(CycleInsertion{0, std::move(walk), c});
  }
  decision.reachable = true;
  decision.witness = std::move(w);
  return decision;
}

}  // namespace footlab::automata
