#include "automata/four_vectors.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>

#include "automata/four_vectors_box.hpp"
#include "automata/witness_check.hpp"
#include "support/error.hpp"

namespace footlab::automata {

namespace {
constexpr TransitionId kNone = static_cast<TransitionId>(-1);

// Breadth-first tree towards `root` (backward: parent[s] is the first transition of a walk
// s -> root) or away from it (forward: parent[s] is the last transition of a walk root -> s).
std::vector<TransitionId> bfs_tree(const Machine& m, StateId root, bool forward) {
  std::vector<std::vector<TransitionId>> adjacency(m.state_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t)
    adjacency[forward ? m.transition(t).from : m.transition(t).to].push_back(t);
  std::vector<TransitionId> parent(m.state_count(), kNone);
  std::vector<char> seen(m.state_count(), 0);
  std::vector<StateId> queue{root};
  seen[root] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (TransitionId t : adjacency[queue[head]]) {
      const StateId next = forward ? m.transition(t).to : m.transition(t).from;
      if (seen[next]) continue;
      seen[next] = 1;
      parent[next] = t;
      queue.push_back(next);
    }
  return parent;
}
bool spans(const std::vector<TransitionId>& parent, StateId root) {
  for (StateId q = 0; q < parent.size(); ++q)
    if (q != root && parent[q] == kNone) return false;
  return true;
}
Path walk_to_root(const Machine& m, const std::vector<TransitionId>& towards, StateId from, StateId root) {
  Path p;
  for (StateId at = from; at != root; at = m.transition(towards[at]).to) p.push_back(towards[at]);
  return p;
}
Path walk_from_root(const Machine& m, const std::vector<TransitionId>& away, StateId root, StateId to) {
  Path p;
  for (StateId at = to; at != root; at = m.transition(away[at]).from) p.push_back(away[at]);
  std::reverse(p.begin(), p.end());
  return p;
}
std::pair<BigInt, BigInt> displacement(const Machine& m, const Path& p) {
  BigInt x = 0, y = 0;
  for (TransitionId t : p) x += m.transition(t).dx, y += m.transition(t).dy;
  return {x, y};
}

// The App. C loops at every state h for transition t1 = (q, d, q'): displacement +2d and -2d.
// App. B follows these loops step by step (d_Delta is the extent of an explicit walk), so the
// U-turn paths are expanded here, within the limit of UturnPaths::explicit_at.
std::vector<std::array<Path, 2>> app_c_loops(const Machine& m, UturnPaths& U, TransitionId t1) {
  const Transition& tr = m.transition(t1);
  const StateId q = tr.from, qp = tr.to;
  const Involution& inv = U.involution();
  const auto& image = U.image();
  const auto to_q = bfs_tree(m, q, false), from_q = bfs_tree(m, q, true);
  Path E = walk_to_root(m, to_q, qp, q);  // B
  const Path B = E;
  E.push_back(t1);
  append(E, U.explicit_at(qp));
  append(E, involute(B, image));
  append(E, U.explicit_at(inv[q]));
  std::vector<std::array<Path, 2>> out(m.state_count());
  for (StateId h = 0; h < m.state_count(); ++h) {
    const Path A = walk_to_root(m, to_q, h, q);
    const Path R = walk_from_root(m, from_q, q, h);
    Path P = A;
    P.push_back(t1);
    append(P, E);
    append(P, R);  // F = R U(h) A^T R^T U(h^T)
    append(P, U.explicit_at(h));
    append(P, involute(A, image));
    append(P, involute(R, image));
    append(P, U.explicit_at(inv[h]));
    Path N = U.explicit_at(h);
    append(N, involute(P, image));
    append(N, U.explicit_at(inv[h]));
    out[h] = {std::move(P), std::move(N)};
  }
  return out;
}

// Interleaves |a| copies of the u-loop (sign of a) with |b| copies of the v-loop so that the
// partial sums stay close to the chord a u + b v.
Path interleave(const std::array<Path, 4>& loops, const BigInt& a, const BigInt& b, const BigInt (&u)[2],
                const BigInt (&v)[2], std::uint64_t max_length, const std::string& what) {
  BigInt ra = abs(a), rb = abs(b);
  const Path& pu = loops[sgn(a) >= 0 ? 0 : 1];
  const Path& pv = loops[sgn(b) >= 0 ? 2 : 3];
  const BigInt su[2] = {sgn(a) * u[0], sgn(a) * u[1]}, sv[2] = {sgn(b) * v[0], sgn(b) * v[1]};
  const BigInt target[2] = {a * u[0] + b * v[0], a * u[1] + b * v[1]};
  const BigInt length = ra * static_cast<unsigned long>(pu.size()) + rb * static_cast<unsigned long>(pv.size());
  if (length > BigInt(static_cast<unsigned long>(max_length)))
    throw InputError(what, "the Delta loop would have " + length.get_str() + " transitions (limit " +
                               std::to_string(max_length) + ")");
  Path out;
  BigInt s[2] = {0, 0};
  auto off_chord = [&](const BigInt (&d)[2]) {
    return BigInt(abs((s[0] + d[0]) * target[1] - (s[1] + d[1]) * target[0]));
  };
  while (sgn(ra) > 0 || sgn(rb) > 0) {
    const bool take_u = sgn(rb) == 0 || (sgn(ra) > 0 && off_chord(su) <= off_chord(sv));
    const BigInt(&d)[2] = take_u ? su : sv;
    append(out, take_u ? pu : pv);
    s[0] += d[0];
    s[1] += d[1];
    (take_u ? ra : rb) -= 1;
  }
  return out;
}

std::int64_t path_extent(const Machine& m, const Path& p) {
  BigInt x = 0, y = 0, e = 0;
  for (TransitionId t : p) {
    x += m.transition(t).dx;
    y += m.transition(t).dy;
    e = std::max({e, BigInt(abs(x)), BigInt(abs(y))});
  }
  ensure(support::fits_int64(e), "path_extent: beyond 64 bits");
  return e.get_si();
}
}  // namespace

FourVectorsAttempt four_vectors_app_c(const Machine& m, UturnPaths& U) {
  FourVectorsAttempt out;
  if (!spans(bfs_tree(m, 0, true), 0) || !spans(bfs_tree(m, 0, false), 0)) {
    out.reason = "the machine is not strongly connected (Thm 2.3.3 needs it)";
    return out;
  }
  TransitionId first = kNone, second = kNone;
  BigInt best = 0;
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    if (first == kNone) {
      if (sgn(tr.dx) != 0 || sgn(tr.dy) != 0) first = t;
      continue;
    }
    const Transition& f = m.transition(first);
    const BigInt cross = abs(f.dx * tr.dy - f.dy * tr.dx);
    if (sgn(cross) != 0 && (second == kNone || cross < best)) second = t, best = cross;
  }
  if (second == kNone) {
    out.reason = "all transitions are collinear (Thm 2.3.3 needs two non-collinear ones)";
    return out;
  }
  FourVectors fv;
  fv.first = first;
  fv.second = second;
  fv.ux = 2 * m.transition(first).dx;
  fv.uy = 2 * m.transition(first).dy;
  fv.vx = 2 * m.transition(second).dx;
  fv.vy = 2 * m.transition(second).dy;
  fv.delta = fv.uy * fv.vx - fv.ux * fv.vy;
  const auto lu = app_c_loops(m, U, first), lv = app_c_loops(m, U, second);
  fv.loops.resize(m.state_count());
  fv.delta_loops.resize(m.state_count());
  const BigInt u[2] = {fv.ux, fv.uy}, v[2] = {fv.vx, fv.vy};
  for (StateId h = 0; h < m.state_count(); ++h) {
    fv.loops[h] = {lu[h][0], lu[h][1], lv[h][0], lv[h][1]};
    const std::string what = "four-vectors loops of " + m.state_name(h);
    const std::uint64_t cap = 10'000'000;
    // (D, 0) = -v2 u + u2 v; (0, D) = v1 u - u1 v.
    fv.delta_loops[h] = {interleave(fv.loops[h], -fv.vy, fv.uy, u, v, cap, what),
                         interleave(fv.loops[h], fv.vy, -fv.uy, u, v, cap, what),
                         interleave(fv.loops[h], fv.vx, -fv.ux, u, v, cap, what),
                         interleave(fv.loops[h], -fv.vx, fv.ux, u, v, cap, what)};
    for (const Path& p : fv.delta_loops[h]) fv.d_delta = std::max(fv.d_delta, path_extent(m, p));
  }
  out.property = std::move(fv);
  return out;
}

Box witness_bounding_box(const Machine& m, const Configuration& source, const Witness& w) {
  Box box{source.x, source.x, source.y, source.y};
  auto cover = [&](const BigInt& x0, const BigInt& x1, const BigInt& y0, const BigInt& y1) {
    box.x0 = std::min(box.x0, x0), box.x1 = std::max(box.x1, x1);
    box.y0 = std::min(box.y0, y0), box.y1 = std::max(box.y1, y1);
  };
  BigInt x = source.x, y = source.y;
  std::size_t next = 0;
  for (std::size_t p = 0; p <= w.walk.size(); ++p) {
    for (; next < w.cycles.size() && w.cycles[next].position == p; ++next) {
      const CycleInsertion& c = w.cycles[next];
      BigInt ox = 0, oy = 0, lx = 0, hx = 0, ly = 0, hy = 0;
      for (TransitionId t : c.cycle) {
        ox += m.transition(t).dx, oy += m.transition(t).dy;
        lx = std::min(lx, ox), hx = std::max(hx, ox), ly = std::min(ly, oy), hy = std::max(hy, oy);
      }
      const BigInt sx = (c.repetitions - 1) * ox, sy = (c.repetitions - 1) * oy;
      cover(x + lx + std::min(BigInt(0), sx), x + hx + std::max(BigInt(0), sx), y + ly + std::min(BigInt(0), sy),
            y + hy + std::max(BigInt(0), sy));
      x += c.repetitions * ox;
      y += c.repetitions * oy;
    }
    if (p == w.walk.size()) break;
    x += m.transition(w.walk[p]).dx;
    y += m.transition(w.walk[p]).dy;
    cover(x, x, y, y);
  }
  return box;
}

namespace {
Witness concat(Witness a, const Witness& b) {
  const std::size_t shift = a.walk.size();
  append(a.walk, b.walk);
  for (CycleInsertion c : b.cycles) {
    c.position += shift;
    a.cycles.push_back(std::move(c));
  }
  return a;
}
Witness explicit_walk(Path p) { return Witness{std::move(p), {}}; }

BigInt floor_div(const BigInt& a, const BigInt& b) {
  BigInt q;
  mpz_fdiv_q(q.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  return q;
}
std::int64_t floor_mod(const BigInt& a, std::int64_t d) {
  BigInt r;
  mpz_fdiv_r(r.get_mpz_t(), a.get_mpz_t(), BigInt(static_cast<long>(d)).get_mpz_t());
  return r.get_si();
}

// The procedure of App. B for one machine and its Four-Vectors loops.
class Procedure {
 public:
  Procedure(const Machine& m, const Guards& g, const FourVectors& fv, FourVecResult& r, const std::string& where)
      : m_(m), g_(g), fv_(fv), r_(r), where_(where) {
    D_ = BigInt(abs(fv.delta)).get_si();
    if (static_cast<double>(m.state_count()) * D_ * D_ > 2e7)
      throw InputError(where, "|Delta| = " + std::to_string(D_) + " makes the residue graph Q x (Z/|Delta|)^2 too large");
    tables_.resize(m.state_count());
    in_.resize(m.state_count());
    for (TransitionId t = 0; t < m.transition_count(); ++t) in_[m.transition(t).to].push_back(t);
  }

  bool outside(const Configuration& c) const { return abs(c.x) > r_.radius || abs(c.y) > r_.radius; }

  // Free reachability (no guards) from c to d: a witness from c, or nothing.
  std::optional<Witness> free_walk(const Configuration& c, const Configuration& d) {
    const std::vector<std::uint32_t>& parent = table(d.state);
    const BigInt ex = d.x - c.x, ey = d.y - c.y;
    std::int64_t rx = floor_mod(ex, D_), ry = floor_mod(ey, D_);
    if (!parent[node(c.state, rx, ry)]) return std::nullopt;
    Witness w;
    StateId at = c.state;
    while (!(at == d.state && rx == 0 && ry == 0)) {
      const TransitionId t = parent[node(at, rx, ry)] - 1;
      const Transition& tr = m_.transition(t);
      w.walk.push_back(t);
      rx = floor_mod(BigInt(static_cast<long>(rx)) - tr.dx, D_);
      ry = floor_mod(BigInt(static_cast<long>(ry)) - tr.dy, D_);
      at = tr.to;
    }
    auto [wx, wy] = displacement(m_, w.walk);
    loop(w, c.state, 0, (ex - wx) / D_, 0);
    loop(w, c.state, 1, (ey - wy) / D_, 0);
    return w;
  }
  bool free_reachable(const Configuration& c, const Configuration& d) {
    return table(d.state)[node(c.state, floor_mod(d.x - c.x, D_), floor_mod(d.y - c.y, D_))] != 0;
  }

  // Lemma B.0.1: c, d outside S(R) and d freely reachable from c: go far along a direction safe
  // from both, follow the free path translated, come back.
  Witness lemma(const Configuration& c, const Configuration& d) {
    Witness free = *free_walk(c, d);
    for (int axis = 0; axis < 2; ++axis)
      for (int sign : {1, -1}) {
        if (!safe(c, axis, sign) || !safe(d, axis, sign)) continue;
        const Box b = witness_bounding_box(m_, c, free);
        const BigInt need = sign > 0 ? BigInt(r_.d_obs - (axis ? b.y0 : b.x0)) : BigInt(r_.d_obs + (axis ? b.y1 : b.x1));
        const BigInt k = std::max(BigInt(0), BigInt(floor_div(need, BigInt(static_cast<long>(D_))) + 1));
        Witness w;
        loop(w, c.state, axis, sign * k, 0);
        w = concat(std::move(w), free);
        loop(w, d.state, axis, -sign * k, w.walk.size());
        return w;
      }
    throw InternalError("Lemma B.0.1: no direction is safe from both configurations");
  }

  FourVecResult& run(const Configuration& s, const Configuration& t) {
    if (!g_.allows(s) || !g_.allows(t)) {
      r_.reason = std::string(g_.allows(s) ? "the target" : "the source") + " configuration is forbidden";
      return r_;
    }
    const bool s_out = outside(s), t_out = outside(t);
    r_.app_b_case = s_out && t_out ? 1 : !s_out && t_out ? 2 : s_out ? 3 : 4;
    std::optional<Witness> w;
    if (r_.app_b_case == 1) {
      r_.candidates = 1;
      if (free_reachable(s, t)) w = lemma(s, t);
    } else if (r_.app_b_case == 2) {
      BoxSearch box = search(s, true);
      for (const auto& e : box.crossings()) {
        ++r_.candidates;
        if (!free_reachable(e.outside, t)) continue;
        Path p = box.walk(e.inside);
        p.push_back(e.transition);
        w = concat(explicit_walk(std::move(p)), lemma(e.outside, t));
        break;
      }
    } else if (r_.app_b_case == 3) {
      BoxSearch box = search(t, false);
      for (const auto& e : box.crossings()) {
        ++r_.candidates;
        if (!free_reachable(s, e.outside)) continue;
        Path p{e.transition};
        append(p, box.walk(e.inside));
        w = concat(lemma(s, e.outside), explicit_walk(std::move(p)));
        break;
      }
    } else {
      BoxSearch forward = search(s, true);
      if (forward.visited(t)) {
        w = explicit_walk(forward.walk(t));
      } else {
        BoxSearch backward = search(t, false);
        w = connect(forward, backward);
      }
    }
    r_.reachable = w.has_value();
    if (w) {
      const WitnessCheck check = check_guarded_witness(m_, g_, s, t, *w);
      ensure(check.ok, [&] { return "reach_fourvec: the witness does not replay against the guards: " + check.failure; });
      r_.witness = std::move(w);
    }
    r_.reason = std::string(r_.reachable ? "reachable" : "unreachable") + " (App. B, case " +
                std::to_string(r_.app_b_case) + ")";
    return r_;
  }

 private:
  // Case 4: a first configuration outside (forward crossing) and a last one (backward
  // crossing) with the second freely reachable from the first. Crossings are grouped by
  // (state, residue) since free reachability depends only on those.
  std::optional<Witness> connect(const BoxSearch& forward, const BoxSearch& backward) {
    auto key = [&](const Configuration& c) {
      return std::make_tuple(c.state, floor_mod(c.x, D_), floor_mod(c.y, D_));
    };
    std::map<std::tuple<StateId, std::int64_t, std::int64_t>, const BoxSearch::Crossing*> firsts, lasts;
    for (const auto& e : forward.crossings()) firsts.emplace(key(e.outside), &e);
    for (const auto& e : backward.crossings()) lasts.emplace(key(e.outside), &e);
    r_.candidates = firsts.size() + lasts.size();
    for (const auto& [k2, e2] : lasts)
      for (const auto& [k1, e1] : firsts) {
        if (!free_reachable(e1->outside, e2->outside)) continue;
        Path p = forward.walk(e1->inside);
        p.push_back(e1->transition);
        Path q{e2->transition};
        append(q, backward.walk(e2->inside));
        return concat(concat(explicit_walk(std::move(p)), lemma(e1->outside, e2->outside)), explicit_walk(std::move(q)));
      }
    return std::nullopt;
  }

  BoxSearch search(const Configuration& start, bool forward) {
    BoxSearch box(m_, g_, r_.radius, forward, start, 50'000'000, where_);
    r_.box_configurations += box.visited_count();
    return box;
  }

  // Repeating the (+-D along axis) loop of `state` from c, or the target side backwards,
  // never meets S(d_obs): the loops stay within d_Delta of their start.
  bool safe(const Configuration& c, int axis, int sign) const {
    const BigInt& along = axis ? c.y : c.x;
    const BigInt& across = axis ? c.x : c.y;
    return sign * along - r_.d_delta > r_.d_obs || abs(across) - r_.d_delta > r_.d_obs;
  }

  // Inserts `count` (signed) repetitions of the loop moving by count x |Delta| along `axis`.
  void loop(Witness& w, StateId state, int axis, const BigInt& count, std::size_t position) {
    if (sgn(count) == 0) return;
    const bool positive_delta = sgn(fv_.delta) > 0;
    const int index = 2 * axis + (((sgn(count) > 0) == positive_delta) ? 0 : 1);
    w.cycles.push_back(CycleInsertion{position, fv_.delta_loops[state][index], abs(count)});
  }

  std::uint64_t node(StateId q, std::int64_t rx, std::int64_t ry) const {
    return (q * static_cast<std::uint64_t>(D_) + static_cast<std::uint64_t>(rx)) * static_cast<std::uint64_t>(D_) +
           static_cast<std::uint64_t>(ry);
  }
  // Backward BFS on Q x (Z/D)^2 from (target, 0, 0): parent[(p, r)] = 1 + the first transition
  // of a walk p -> target of displacement = r (mod D); the root is marked with max.
  const std::vector<std::uint32_t>& table(StateId target) {
    std::vector<std::uint32_t>& parent = tables_[target];
    if (!parent.empty()) return parent;
    parent.assign(m_.state_count() * static_cast<std::size_t>(D_ * D_), 0);
    std::vector<std::uint64_t> queue{node(target, 0, 0)};
    parent[queue[0]] = std::numeric_limits<std::uint32_t>::max();
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::uint64_t v = queue[head];
      const StateId q = v / static_cast<std::uint64_t>(D_ * D_);
      const std::int64_t rx = static_cast<std::int64_t>((v / D_) % D_), ry = static_cast<std::int64_t>(v % D_);
      for (TransitionId t : in_[q]) {
        const Transition& tr = m_.transition(t);
        const std::uint64_t u = node(tr.from, floor_mod(tr.dx + rx, D_), floor_mod(tr.dy + ry, D_));
        if (parent[u]) continue;
        parent[u] = static_cast<std::uint32_t>(t + 1);
        queue.push_back(u);
      }
    }
    r_.residue_nodes += queue.size();
    return parent;
  }

  const Machine& m_;
  const Guards& g_;
  const FourVectors& fv_;
  FourVecResult& r_;
  std::string where_;
  std::int64_t D_ = 1;
  std::vector<std::vector<std::uint32_t>> tables_;
  std::vector<std::vector<TransitionId>> in_;
};
}  // namespace

FourVecResult reach_fourvec(const Machine& m, const Guards& guards, UturnPaths& uturn, const Configuration& from,
                            const Configuration& to, const std::string& where) {
  const auto start = std::chrono::steady_clock::now();
  if (!guards.all_finite()) throw InputError(where, "the Four-Vectors procedure needs finite guards (lists of points)");
  FourVecResult r;
  const FourVectorsAttempt attempt = four_vectors_app_c(m, uturn);
  if (!attempt.property) {
    r.reason = "the Four-Vectors property is not established: " + attempt.reason;
  } else {
    const FourVectors& fv = *attempt.property;
    r.property = true;
    r.delta = fv.delta;
    const BigInt d_obs = guards.obstacle_radius();
    if (!support::fits_int64(d_obs) || d_obs > 1'000'000) throw InputError(where, "obstacles too far out: d_obs = " + d_obs.get_str());
    r.d_obs = d_obs.get_si();
    r.d_delta = fv.d_delta;
    r.radius = r.d_obs + r.d_delta + 1;
    Procedure(m, guards, fv, r, where).run(from, to);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

FourVecResult reach_fourvec(const Machine& m, const Configuration& from, const Configuration& to, const std::string& where) {
  const Guards guards = machine_guards(m, where);
  std::optional<Involution> inv = machine_involution(m, where);
  if (!inv) {
    InvolutionSearch search = search_involution(m);
    if (!search.involution) {
      FourVecResult r;
      r.reason = "the machine has no involution satisfying conditions 1-2 of Def. 2.2.4 (U-turn property), so "
                 "Thm 2.3.3 does not give the Four-Vectors property";
      return r;
    }
    inv = search.involution;
  }
  const InvolutionCheck check = check_involution(m, *inv);
  if (!check.ok) {
    FourVecResult r;
    r.reason = "no U-turn property: " + check.reason;
    return r;
  }
  UturnPaths uturn(m, *inv);
  return reach_fourvec(m, guards, uturn, from, to, where);
}

support::Json fourvec_result_to_json(const Machine& m, const FourVecResult& r) {
  support::Json j;
  j["engine"] = "fourvec";
  j["property"] = r.property;
  j["reachable"] = r.property ? support::Json(r.reachable) : support::Json(nullptr);
  j["reason"] = r.reason;
  j["witness"] = r.witness ? witness_to_json(m, *r.witness) : support::Json(nullptr);
  j["app_b_case"] = r.app_b_case;
  j["delta"] = r.delta.get_str();
  j["d_obs"] = r.d_obs;
  j["d_delta"] = r.d_delta;
  j["radius"] = r.radius;
  j["box_configurations"] = r.box_configurations;
  j["candidates"] = r.candidates;
  j["residue_nodes"] = r.residue_nodes;
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace footlab::automata
