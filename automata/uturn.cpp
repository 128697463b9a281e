#include "automata/uturn.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <string_view>

#include "automata/reach.hpp"
#include "automata/witness_check.hpp"
#include "support/error.hpp"

namespace footlab::automata {

namespace {
std::size_t hash_bigint(const BigInt& v) {
  const mpz_srcptr z = v.get_mpz_t();
  const std::size_t limbs = mpz_size(z);
  std::string_view bytes(reinterpret_cast<const char*>(mpz_limbs_read(z)), limbs * sizeof(mp_limb_t));
  return std::hash<std::string_view>{}(bytes) ^ (mpz_sgn(z) < 0 ? 0x9e3779b97f4a7c15ULL : 0);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

std::size_t TransitionIndex::Hash::operator()(const Key& k) const {
  std::size_t h = k.from * 0x100000001b3ULL ^ (k.to + 0x9e3779b9);
  h ^= hash_bigint(k.dx) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= hash_bigint(k.dy) + 0x7f4a7c159e3779b9ULL + (h << 6) + (h >> 2);
  return h;
}

namespace {
std::uint64_t mix(std::uint64_t h) {  // splitmix64 finaliser
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}
std::uint64_t small_hash(StateId from, std::int64_t dx, std::int64_t dy, StateId to) {
  return mix(mix(mix(from * 0x9e3779b97f4a7c15ULL + to) + static_cast<std::uint64_t>(dx)) + static_cast<std::uint64_t>(dy));
}
}  // namespace

TransitionIndex::TransitionIndex(const Machine& m) : machine_(&m) {
  const BigInt limit = BigInt(1) << 62;
  dx_.resize(m.transition_count());
  dy_.resize(m.transition_count());
  for (TransitionId t = 0; t < m.transition_count() && small_; ++t) {
    const Transition& tr = m.transition(t);
    small_ = abs(tr.dx) < limit && abs(tr.dy) < limit && m.transition_count() < (1u << 31);
    if (small_) dx_[t] = tr.dx.get_si(), dy_[t] = tr.dy.get_si();
  }
  if (small_) {
    std::size_t capacity = 16;
    while (capacity < 2 * m.transition_count()) capacity *= 2;
    slots_.assign(capacity, 0);
    for (TransitionId t = 0; t < m.transition_count(); ++t) {
      const Transition& tr = m.transition(t);
      if (find_small(tr.from, dx_[t], dy_[t], tr.to)) continue;  // a repeated tuple: keep the first
      std::size_t i = small_hash(tr.from, dx_[t], dy_[t], tr.to) & (capacity - 1);
      while (slots_[i]) i = (i + 1) & (capacity - 1);
      slots_[i] = static_cast<std::uint32_t>(t + 1);
    }
    return;
  }
  dx_.clear();
  dy_.clear();
  index_.reserve(m.transition_count() * 2);
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    index_.emplace(Key{tr.from, tr.to, tr.dx, tr.dy}, t);
  }
}

std::optional<TransitionId> TransitionIndex::find_small(StateId from, std::int64_t dx, std::int64_t dy, StateId to) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = small_hash(from, dx, dy, to) & mask; slots_[i]; i = (i + 1) & mask) {
    const TransitionId t = slots_[i] - 1;
    if (dx_[t] == dx && dy_[t] == dy) {
      const Transition& tr = machine_->transition(t);
      if (tr.from == from && tr.to == to) return t;
    }
  }
  return std::nullopt;
}

std::optional<TransitionId> TransitionIndex::find(StateId from, const BigInt& dx, const BigInt& dy, StateId to) const {
  if (small_) {
    const BigInt limit = BigInt(1) << 62;
    if (!(abs(dx) < limit && abs(dy) < limit)) return std::nullopt;
    return find_small(from, dx.get_si(), dy.get_si(), to);
  }
  auto it = index_.find(Key{from, to, dx, dy});
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::optional<TransitionId> TransitionIndex::find_negated(StateId from, TransitionId t, StateId to) const {
  if (small_) return find_small(from, -dx_[t], -dy_[t], to);
  const Transition& tr = machine_->transition(t);
  return find(from, -tr.dx, -tr.dy, to);
}

namespace {
std::string no_image_reason(const Machine& m, const Involution& inv, TransitionId t) {
  const Transition& tr = m.transition(t);
  return "condition 2 of Def. 2.2.4 fails: transition (" + m.state_name(tr.from) + ", " + tr.dx.get_str() + ", " +
         tr.dy.get_str() + ", " + m.state_name(tr.to) + ") has no image (" + m.state_name(inv[tr.from]) + ", " +
         BigInt(-tr.dx).get_str() + ", " + BigInt(-tr.dy).get_str() + ", " + m.state_name(inv[tr.to]) + ")";
}

// Condition 2 with big weights: every image looked up in the hash index.
bool images_by_index(const Machine& m, const Involution& inv, InvolutionCheck& out) {
  const TransitionIndex index(m);
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    auto u = index.find_negated(inv[tr.from], t, inv[tr.to]);
    if (!u) {
      out.reason = no_image_reason(m, inv, t);
      return false;
    }
    out.image[t] = *u;
  }
  return true;
}

// Condition 2 with machine-integer weights, pair by pair {q, q^T} on the flat layout: the image
// (q'^T, -x, -y) of every edge of q must be an edge (target, x, y) of q^T, and the other way
// round, both checked while the two rows are in the cache (the row of q^T, at a random place,
// prefetched a few pairs ahead). No hashing: a state of degree d <= kDirect is matched by a
// direct scan of the (contiguous) edges of q^T, at most kDirect comparisons per edge; a larger
// one by sorting both lists and merging, O(d log d). Among repeated tuples the first transition
// is the image, as with the index.
// `weights` is the layout's weight array (FlatMachine::with_weights), narrow or not.
template <class Weight>
bool images_by_merge(const FlatMachine& f, const Weight* weights, const Involution& inv, InvolutionCheck& out) {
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
    const std::int64_t dx = -weights[e].dx, dy = -weights[e].dy;
    std::uint32_t u = p0;
    while (u < p1 && !(f.target(u) == to && weights[u].dx == dx && weights[u].dy == dy)) ++u;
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
    for (std::uint32_t e = q0; e < q1; ++e) images.push_back(Key{image_of[f.target(e)], -weights[e].dx, -weights[e].dy, e});
    for (std::uint32_t e = p0; e < p1; ++e) edges.push_back(Key{f.target(e), weights[e].dx, weights[e].dy, e});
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
      // The partner's row, every line of it, when the pair is checked there (at the smaller state).
      const std::uint32_t p = image_of[q + kAhead / 2];
      if (p >= q + kAhead / 2) {
        const std::uint32_t p0 = f.out_begin[p], p1 = f.out_begin[p + 1];
        prefetch_range(f.head.data() + p0, f.head.data() + p1);
        prefetch_range(weights + p0, weights + p1);
      }
    }
    const std::uint32_t p = image_of[q];
    if (p < q) continue;  // the pair was checked at p
    if (!match(q, p)) return false;
  }
  return true;
}
}  // namespace

InvolutionCheck check_involution(const Machine& m, const Involution& inv) {
  const FlatMachine flat(m);
  InvolutionCheck check = check_involution(flat, inv);
  image_by_transition(flat, check);
  return check;
}

void image_by_transition(const FlatMachine& f, InvolutionCheck& check) {
  if (!check.ok || check.edge_image.empty()) return;
  check.image.resize(f.edges());
  for (std::uint32_t e = 0; e < f.edges(); ++e) check.image[f.id[e]] = f.id[check.edge_image[e]];
  check.edge_image.clear();
}

InvolutionCheck check_involution(const FlatMachine& f, const Involution& inv) {
  const Machine& m = *f.machine;
  InvolutionCheck out;
  if (inv.size() != m.state_count()) {
    out.reason = "the involution has " + std::to_string(inv.size()) + " images for " +
                 std::to_string(m.state_count()) + " states";
    return out;
  }
  for (StateId q = 0; q < inv.size(); ++q) {
    if (inv[q] >= m.state_count() || inv[inv[q]] != q) {
      out.reason = "condition 1 of Def. 2.2.4 fails: (" + m.state_name(q) + "^T)^T != " + m.state_name(q);
      return out;
    }
  }
  if (f.small) {
    out.edge_image.resize(f.edges());
    out.ok = f.with_weights([&](const auto* weights) { return images_by_merge(f, weights, inv, out); });
  } else {
    out.image.resize(m.transition_count());
    out.ok = images_by_index(m, inv, out);
  }
  if (!out.ok) out.image.clear(), out.edge_image.clear();
  return out;
}

namespace {
// The multiset of outgoing and incoming displacements of a state, negated or not: condition 2
// maps the outgoing transitions of q bijectively onto the negated ones of q^T, so
// signature(q^T) = negated signature(q) is necessary.
std::string signature(const Machine& m, const std::vector<std::vector<TransitionId>>& out,
                      const std::vector<std::vector<TransitionId>>& in, StateId q, bool negate) {
  auto list = [&](const std::vector<TransitionId>& ids) {
    std::vector<std::string> items;
    items.reserve(ids.size());
    for (TransitionId t : ids) {
      const Transition& tr = m.transition(t);
      items.push_back(BigInt(negate ? -tr.dx : tr.dx).get_str() + "," + BigInt(negate ? -tr.dy : tr.dy).get_str());
    }
    std::sort(items.begin(), items.end());
    std::string s;
    for (auto& i : items) s += i + ";";
    return s;
  };
  return list(out[q]) + "|" + list(in[q]);
}
}  // namespace

InvolutionSearch search_involution(const Machine& m, std::uint64_t max_nodes) {
  const auto start = std::chrono::steady_clock::now();
  InvolutionSearch result;
  const std::size_t n = m.state_count();
  const auto out = m.outgoing();
  std::vector<std::vector<TransitionId>> in(n);
  for (TransitionId t = 0; t < m.transition_count(); ++t) in[m.transition(t).to].push_back(t);
  std::map<std::string, std::vector<StateId>> by_signature;
  std::vector<std::string> negated(n);
  for (StateId q = 0; q < n; ++q) {
    by_signature[signature(m, out, in, q, false)].push_back(q);
    negated[q] = signature(m, out, in, q, true);
  }
  result.signature_classes = by_signature.size();
  std::vector<std::vector<StateId>> candidates(n);
  for (StateId q = 0; q < n; ++q) {
    auto it = by_signature.find(negated[q]);
    if (it == by_signature.end()) {
      result.seconds = seconds_since(start);
      return result;  // no state can be q^T
    }
    candidates[q] = it->second;
  }
  const TransitionIndex index(m);
  constexpr StateId kNone = static_cast<StateId>(-1);
  std::vector<StateId> image(n, kNone);
  // The transitions at q whose other end is assigned must have their image.
  auto consistent_at = [&](StateId q) {
    for (TransitionId t : out[q]) {
      const Transition& tr = m.transition(t);
      if (image[tr.to] != kNone && !index.find_negated(image[q], t, image[tr.to])) return false;
    }
    for (TransitionId t : in[q]) {
      const Transition& tr = m.transition(t);
      if (image[tr.from] != kNone && !index.find_negated(image[tr.from], t, image[q])) return false;
    }
    return true;
  };
  bool exhausted = false;
  std::function<bool()> solve = [&]() -> bool {
    // Most constrained unassigned state first (fewest free candidates).
    StateId best = kNone;
    std::size_t best_count = 0;
    for (StateId q = 0; q < n; ++q) {
      if (image[q] != kNone) continue;
      std::size_t c = 0;
      for (StateId p : candidates[q]) c += image[p] == kNone;
      if (best == kNone || c < best_count) best = q, best_count = c;
      if (c == 0) return false;
    }
    if (best == kNone) return true;
    for (StateId p : candidates[best]) {
      if (image[p] != kNone) continue;
      if (++result.nodes > max_nodes) {
        exhausted = true;
        return false;
      }
      image[best] = p;
      image[p] = best;
      if (consistent_at(best) && consistent_at(p) && solve()) return true;
      image[best] = kNone;
      image[p] = kNone;
      if (exhausted) return false;
    }
    return false;
  };
  if (solve()) {
    ensure(check_involution(m, image).ok, "search_involution: the involution found violates Def. 2.2.4");
    result.involution = image;
  }
  result.exhausted = exhausted;
  result.seconds = seconds_since(start);
  return result;
}

Involution involution_from_json(const Machine& m, const support::JsonField& field) {
  field.expect_object();
  std::vector<std::optional<StateId>> map(m.state_count());
  for (auto it = field.json().begin(); it != field.json().end(); ++it) {
    const support::JsonField value = field[it.key()];
    auto q = m.find_state(it.key());
    if (!q) value.fail("unknown state '" + it.key() + "'");
    if (!value.json().is_string()) value.fail("expected a state name (string)");
    auto p = m.find_state(value.as_string());
    if (!p) value.fail("unknown state '" + value.as_string() + "'");
    map[*q] = *p;
  }
  Involution inv(m.state_count());
  for (StateId q = 0; q < m.state_count(); ++q) {
    if (!map[q]) field.fail("no image for state '" + m.state_name(q) + "'");
    inv[q] = *map[q];
  }
  for (StateId q = 0; q < m.state_count(); ++q)
    if (inv[inv[q]] != q)
      field[m.state_name(q)].fail("not an involution: " + m.state_name(q) + " -> " + m.state_name(inv[q]) + " -> " +
                                  m.state_name(inv[inv[q]]) + " (condition 1 of Def. 2.2.4)");
  return inv;
}

Involution read_involution(const Machine& m, const std::filesystem::path& path) {
  const support::Json doc = support::read_json_file(path);
  return involution_from_json(m, support::JsonField(doc, support::json_root_name(path)));
}

std::optional<Involution> machine_involution(const Machine& m, const std::string& where) {
  if (!m.uturn) return std::nullopt;
  const Involution& inv = *m.uturn;
  for (StateId q = 0; q < m.state_count(); ++q)
    if (inv[inv[q]] != q)
      throw InputError(where + ": uturn." + m.state_name(q), "not an involution: " + m.state_name(q) + " -> " +
                                                              m.state_name(inv[q]) + " -> " +
                                                              m.state_name(inv[inv[q]]) + " (condition 1 of Def. 2.2.4)");
  return inv;
}

support::Json involution_to_json(const Machine& m, const Involution& inv) {
  support::Json j = support::Json::object();
  for (StateId q = 0; q < inv.size(); ++q) j[m.state_name(q)] = m.state_name(inv[q]);
  return j;
}

Path involute(const Path& path, const std::vector<TransitionId>& image) {
  Path out;
  out.reserve(path.size());
  for (TransitionId t : path) out.push_back(image.at(t));
  return out;
}

void append(Path& to, const Path& from) { to.insert(to.end(), from.begin(), from.end()); }

UturnPaths::UturnPaths(const Machine& m, Involution inv) : machine_(&m), involution_(std::move(inv)) {
  InvolutionCheck check = check_involution(m, involution_);
  if (!check.ok) throw InputError("uturn", check.reason);
  image_ = std::move(check.image);
  cache_.resize(m.state_count());
  explicit_.resize(m.state_count());
}

const Witness& UturnPaths::at(StateId q) {
  if (cache_[q]) return *cache_[q];
  const StateId p = involution_[q];
  if (p == q) return cache_[q].emplace();
  if (cache_[p]) return cache_[q].emplace(involute(*cache_[p], image_));  // (q^T)^T = q
  ++queries_;
  ReachQuery query{machine_, Configuration{q, 0, 0}, Configuration{p, 0, 0}};
  ReachResult r = reach(query);
  if (!r.reachable)
    throw InputError("uturn", "condition 3 of Def. 2.2.4 fails: " + machine_->state_name(p) +
                                  " is not reachable from " + machine_->state_name(q) + " with displacement (0, 0)");
  return cache_[q].emplace(std::move(*r.witness));
}

const Path& UturnPaths::explicit_at(StateId q, std::uint64_t max_length) {
  if (!explicit_[q]) explicit_[q] = expand(at(q), max_length, "uturn path of " + machine_->state_name(q));
  return *explicit_[q];
}

UturnReport check_uturn(const Machine& m, const std::optional<Involution>& given) {
  const auto start = std::chrono::steady_clock::now();
  UturnReport report;
  if (given) {
    report.involution = given;
  } else {
    report.searched = true;
    report.search = search_involution(m);
    if (!report.search.involution) {
      report.reason = report.search.exhausted
                          ? "the search for an involution stopped after " + std::to_string(report.search.nodes) +
                                " assignments without an answer"
                          : "no permutation satisfies conditions 1 and 2 of Def. 2.2.4";
      report.seconds = seconds_since(start);
      return report;
    }
    report.involution = report.search.involution;
  }
  const InvolutionCheck check = check_involution(m, *report.involution);
  if (!check.ok) {
    report.reason = check.reason;
    report.seconds = seconds_since(start);
    return report;
  }
  const Involution& inv = *report.involution;
  report.witnesses.resize(m.state_count());
  for (StateId q = 0; q < m.state_count(); ++q) {
    if (inv[q] == q) {
      report.witnesses[q] = Witness{};
      continue;
    }
    // (q^T)^T = q: the U-turn of q^T is the image of the one of q, so one query per pair.
    if (inv[q] < q && report.witnesses[inv[q]]) {
      Witness w = involute(*report.witnesses[inv[q]], check.image);
      const Configuration from{q, 0, 0}, to{inv[q], 0, 0};
      ensure(check_witness(m, from, to, w).ok, "check_uturn: the involuted U-turn path does not replay");
      report.witnesses[q] = std::move(w);
      continue;
    }
    ReachQuery query{&m, Configuration{q, 0, 0}, Configuration{inv[q], 0, 0}};
    ReachResult r = reach(query);
    if (!r.reachable) {
      report.reason = "condition 3 of Def. 2.2.4 fails: " + m.state_name(inv[q]) + " is not reachable from " +
                      m.state_name(q) + " with displacement (0, 0)";
      report.seconds = seconds_since(start);
      return report;
    }
    report.witnesses[q] = std::move(r.witness);
  }
  report.uturn = true;
  report.reason = "conditions 1-3 of Def. 2.2.4 hold";
  report.seconds = seconds_since(start);
  return report;
}

support::Json uturn_report_to_json(const Machine& m, const UturnReport& r) {
  support::Json j;
  j["uturn"] = r.uturn;
  j["involution"] = r.involution ? involution_to_json(m, *r.involution) : support::Json(nullptr);
  j["reason"] = r.reason;
  j["searched"] = r.searched;
  if (r.searched)
    j["search"] = {{"nodes", r.search.nodes},
                   {"signature_classes", r.search.signature_classes},
                   {"exhausted", r.search.exhausted},
                   {"seconds", r.search.seconds}};
  support::Json paths = support::Json::object();
  for (StateId q = 0; q < r.witnesses.size(); ++q)
    if (r.witnesses[q]) paths[m.state_name(q)] = witness_to_json(m, *r.witnesses[q]);
  j["uturn_paths"] = std::move(paths);
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace footlab::automata
