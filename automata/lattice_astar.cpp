#include "automata/lattice_astar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "support/error.hpp"

namespace footlab::automata {

namespace {

struct Step {
  StateId to;
  std::int64_t dx, dy;
  TransitionId id;
};

// The machine's transitions by source state, as machine integers (InputError beyond 32 bits:
// positions then stay far inside 64 bits for any search that fits in memory).
std::vector<std::vector<Step>> small_adjacency(const Machine& m, std::int64_t& longest_sq) {
  std::vector<std::vector<Step>> out(m.state_count());
  longest_sq = 0;
  const BigInt limit = BigInt(1) << 31;
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    if (abs(tr.dx) >= limit || abs(tr.dy) >= limit) throw InputError("machine", "lattice A* needs weights below 2^31");
    const std::int64_t dx = tr.dx.get_si(), dy = tr.dy.get_si();
    out[tr.from].push_back({tr.to, dx, dy, t});
    longest_sq = std::max(longest_sq, dx * dx + dy * dy);
  }
  return out;
}

// Configurations as (state, x, y) keys of a hash map.
struct Key {
  StateId q;
  std::int64_t x, y;
  bool operator==(const Key& o) const { return q == o.q && x == o.x && y == o.y; }
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = k.q * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.x) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.y) + 0x85157AF5ull + (h << 6) + (h >> 2);
    return h;
  }
};

// The least k >= 0 with k^2 * longest_sq >= d2 (exact).
std::int64_t steps_lower_bound(__int128 d2, std::int64_t longest_sq) {
  if (d2 == 0) return 0;
  if (longest_sq == 0) return std::numeric_limits<std::int32_t>::max();  // kFar
  std::int64_t k = static_cast<std::int64_t>(std::sqrt(static_cast<long double>(d2) / longest_sq));
  while (k > 0 && static_cast<__int128>(k - 1) * (k - 1) * longest_sq >= d2) --k;
  while (static_cast<__int128>(k) * k * longest_sq < d2) ++k;
  return k;
}

std::int64_t small(const BigInt& v, const char* what) {
  if (!support::fits_int64(v) || abs(v) >= (BigInt(1) << 40)) throw InputError(what, "lattice A* needs coordinates below 2^40");
  return v.get_si();
}

constexpr std::int64_t kFar = std::numeric_limits<std::int32_t>::max();

// The lengths of the shortest walks of each parity from every state to `target` in the graph of
// states: walks[2 q + p] (kFar if none). Every walk of the machine from (q, ...) to the target
// state is at least as long as the one of its parity: with the distance bound above, an
// admissible and consistent heuristic (the alternation of supports and the turns the target's
// orientation needs count as well as the distance).
std::vector<std::int64_t> walks_to(const Machine& m, StateId target) {
  std::vector<std::vector<StateId>> into(m.state_count());
  for (const Transition& t : m.transitions()) into[t.to].push_back(t.from);
  std::vector<std::int64_t> d(2 * m.state_count(), kFar);
  std::vector<std::size_t> queue{2 * target};
  d[2 * target] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t v = queue[head];
    for (StateId from : into[v / 2]) {
      const std::size_t u = 2 * from + (1 - v % 2);
      if (d[u] != kFar) continue;
      d[u] = d[v] + 1;
      queue.push_back(u);
    }
  }
  return d;
}

}  // namespace

LatticeAstarResult lattice_astar(const Machine& m, const Configuration& source, const Configuration& target,
                                 std::uint64_t max_expansions) {
  std::int64_t longest_sq = 0;
  const auto adjacency = small_adjacency(m, longest_sq);
  const std::int64_t tx = small(target.x, "target"), ty = small(target.y, "target");
  const auto walks = walks_to(m, target.state);
  auto h = [&](StateId q, std::int64_t x, std::int64_t y) {
    const __int128 dx = tx - x, dy = ty - y;
    const std::int64_t a = steps_lower_bound(dx * dx + dy * dy, longest_sq);
    std::int64_t best = kFar;
    for (int parity = 0; parity < 2; ++parity) {
      const std::int64_t b = walks[2 * q + parity];
      if (b == kFar) continue;
      std::int64_t v = std::max(a, b);
      if ((v - parity) % 2 != 0) ++v;
      best = std::min(best, v);
    }
    return best;
  };
  struct Node {
    std::int64_t g;
    TransitionId parent;  // transition that reached it (npos at the source)
    Key from;
  };
  constexpr TransitionId kNone = std::numeric_limits<TransitionId>::max();
  std::unordered_map<Key, Node, KeyHash> nodes;
  // (f, -g, insertion order): ties broken towards deeper configurations, then first come.
  using Entry = std::tuple<std::int64_t, std::int64_t, std::uint64_t, Key>;
  auto cmp = [](const Entry& a, const Entry& b) {
    return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a)) > std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b));
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> open(cmp);
  std::uint64_t order = 0;
  const Key start{source.state, small(source.x, "source"), small(source.y, "source")};
  nodes.emplace(start, Node{0, kNone, start});
  open.emplace(h(start.q, start.x, start.y), 0, order++, start);
  const Key goal{target.state, tx, ty};
  LatticeAstarResult r;
  while (!open.empty()) {
    const auto [f, neg_g, ord, key] = open.top();
    open.pop();
    const Node& node = nodes.at(key);
    if (-neg_g != node.g) continue;  // a stale entry
    if (key == goal) {
      r.found = true;
      for (Key k = key; nodes.at(k).parent != kNone; k = nodes.at(k).from) r.walk.push_back(nodes.at(k).parent);
      std::reverse(r.walk.begin(), r.walk.end());
      break;
    }
    if (r.expanded == max_expansions) {
      r.exhausted = true;
      break;
    }
    ++r.expanded;
    const std::int64_t g = node.g + 1;
    for (const Step& s : adjacency[key.q]) {
      const Key next{s.to, key.x + s.dx, key.y + s.dy};
      auto [it, fresh] = nodes.try_emplace(next, Node{g, s.id, key});
      if (!fresh) {
        if (it->second.g <= g) continue;
        it->second = Node{g, s.id, key};
      }
      // A target generated at the popped configuration's f is optimal: no walk is shorter than f.
      if (next == goal && g <= f) {
        r.found = true;
        for (Key k = next; nodes.at(k).parent != kNone; k = nodes.at(k).from) r.walk.push_back(nodes.at(k).parent);
        std::reverse(r.walk.begin(), r.walk.end());
        r.stored = nodes.size();
        return r;
      }
      const std::int64_t hn = h(next.q, next.x, next.y);
      if (hn < kFar) open.emplace(g + hn, -g, order++, next);
    }
  }
  r.stored = nodes.size();
  return r;
}

std::vector<LatticeLayer> lattice_layers(const Machine& m, const Configuration& source, int steps,
                                         std::uint64_t max_configurations) {
  std::int64_t longest_sq = 0;
  const auto adjacency = small_adjacency(m, longest_sq);
  std::unordered_map<Key, int, KeyHash> seen;
  std::vector<LatticeLayer> out{{source.state, small(source.x, "source"), small(source.y, "source"), 0}};
  seen.emplace(Key{out[0].state, out[0].x, out[0].y}, 0);
  for (std::size_t head = 0; head < out.size(); ++head) {
    const LatticeLayer c = out[head];
    if (c.steps == steps) continue;
    for (const Step& s : adjacency[c.state]) {
      const Key next{s.to, c.x + s.dx, c.y + s.dy};
      if (!seen.emplace(next, c.steps + 1).second) continue;
      if (out.size() == max_configurations)
        throw InputError("--steps", "more than " + std::to_string(max_configurations) + " configurations");
      out.push_back({next.q, next.x, next.y, c.steps + 1});
    }
  }
  return out;
}

}  // namespace footlab::automata
