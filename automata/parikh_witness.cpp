#include "automata/parikh_witness.hpp"

#include <algorithm>
#include <deque>
#include <functional>

#include "support/error.hpp"

namespace footlab::automata {

namespace {

// Shortest path source -> target over transitions with a positive count (BFS).
std::vector<TransitionId> simple_path(const Machine& m, StateId source, StateId target,
                                      const std::vector<std::vector<TransitionId>>& out,
                                      const std::vector<BigInt>& counts) {
  if (source == target) return {};
  std::vector<long> via(m.state_count(), -1);
  std::vector<char> seen(m.state_count(), 0);
  std::deque<StateId> queue{source};
  seen[source] = 1;
  while (!queue.empty() && !seen[target]) {
    const StateId q = queue.front();
    queue.pop_front();
    for (TransitionId t : out[q]) {
      const StateId r = m.transition(t).to;
      if (counts[t] > 0 && !seen[r]) {
        seen[r] = 1;
        via[r] = static_cast<long>(t);
        queue.push_back(r);
      }
    }
  }
  ensure(seen[target], "witness_from_counts: the used transitions do not reach the target");
  std::vector<TransitionId> path;
  for (StateId q = target; q != source; q = m.transition(static_cast<TransitionId>(via[q])).from)
    path.insert(path.begin(), static_cast<TransitionId>(via[q]));
  return path;
}

struct Cycle {
  std::vector<TransitionId> edges;
  BigInt repetitions;
};

// Decomposes a circulation (in = out at every state) into simple cycles with multiplicities.
std::vector<Cycle> decompose_circulation(const Machine& m, const std::vector<std::vector<TransitionId>>& out,
                                         std::vector<BigInt> rest) {
  std::vector<Cycle> cycles;
  std::vector<size_t> cursor(m.state_count(), 0);  // first out-edge not yet known to be zero
  auto next_edge = [&](StateId q) -> long {
    while (cursor[q] < out[q].size() && rest[out[q][cursor[q]]] == 0) ++cursor[q];
    return cursor[q] < out[q].size() ? static_cast<long>(out[q][cursor[q]]) : -1;
  };
  std::vector<long> position(m.state_count(), -1);  // index in the current walk, or -1
  for (TransitionId start = 0; start < rest.size(); ++start) {
    while (rest[start] > 0) {
      std::vector<TransitionId> walk;
      std::vector<StateId> visited;
      StateId q = m.transition(start).from;
      while (position[q] < 0) {
        position[q] = static_cast<long>(walk.size());
        visited.push_back(q);
        const long t = next_edge(q);
        ensure(t >= 0, "witness_from_counts: the counts are not a circulation");
        walk.push_back(static_cast<TransitionId>(t));
        q = m.transition(static_cast<TransitionId>(t)).to;
      }
      Cycle c;
      c.edges.assign(walk.begin() + position[q], walk.end());
      for (StateId v : visited) position[v] = -1;
      c.repetitions = rest[c.edges[0]];
      for (TransitionId t : c.edges) c.repetitions = std::min(c.repetitions, rest[t]);
      for (TransitionId t : c.edges) rest[t] -= c.repetitions;
      cycles.push_back(std::move(c));
    }
  }
  return cycles;
}

}  // namespace

Witness witness_from_counts(const Machine& m, StateId source, StateId target, const std::vector<BigInt>& counts) {
  ensure(counts.size() == m.transition_count(), "witness_from_counts: one count per transition");
  const auto out = m.outgoing();
  const std::vector<TransitionId> path = simple_path(m, source, target, out, counts);
  std::vector<BigInt> rest = counts;
  for (TransitionId t : path) {
    rest[t] -= 1;
    ensure(rest[t] >= 0, "witness_from_counts: the path uses a transition more than counted");
  }
  std::vector<Cycle> cycles = decompose_circulation(m, out, std::move(rest));

  // Attach every cycle where it first touches the walk: a tree whose root is the path and whose
  // children are (cycle, offset in the parent where the child's copy is spliced).
  struct Node {
    std::vector<TransitionId> edges;                  // rotated to start at the attachment state
    std::vector<std::pair<size_t, size_t>> children;  // (offset, node index)
    BigInt extra;                                     // repetitions beyond the spliced copy
  };
  std::vector<Node> nodes{Node{path, {}, 0}};
  std::vector<std::vector<size_t>> cycles_through(m.state_count());
  for (size_t c = 0; c < cycles.size(); ++c)
    for (TransitionId t : cycles[c].edges) cycles_through[m.transition(t).from].push_back(c);
  std::vector<char> attached(cycles.size(), 0), touched(m.state_count(), 0);
  std::deque<std::pair<size_t, size_t>> frontier;  // (node, offset) whose state is newly touched
  auto touch_node = [&](size_t node) {
    const Node& n = nodes[node];
    StateId q = node == 0 ? source : m.transition(n.edges[0]).from;
    for (size_t i = 0; i <= n.edges.size(); ++i) {
      if (!touched[q]) {
        touched[q] = 1;
        frontier.emplace_back(node, i);
      }
      if (i < n.edges.size()) q = m.transition(n.edges[i]).to;
    }
  };
  touch_node(0);
  while (!frontier.empty()) {
    auto [node, offset] = frontier.front();
    frontier.pop_front();
    const StateId q = offset == 0 ? (node == 0 ? source : m.transition(nodes[node].edges[0]).from)
                                  : m.transition(nodes[node].edges[offset - 1]).to;
    for (size_t c : cycles_through[q]) {
      if (attached[c]) continue;
      attached[c] = 1;
      std::vector<TransitionId> e = cycles[c].edges;
      size_t k = 0;
      while (m.transition(e[k]).from != q) ++k;
      std::rotate(e.begin(), e.begin() + static_cast<long>(k), e.end());
      nodes.push_back(Node{std::move(e), {}, cycles[c].repetitions - 1});
      nodes[node].children.emplace_back(offset, nodes.size() - 1);
      touch_node(nodes.size() - 1);
    }
  }
  for (size_t c = 0; c < cycles.size(); ++c)
    ensure(attached[c], "witness_from_counts: a used cycle is not connected to the source");

  // Linearise the tree: the walk with every spliced copy, and the remaining repetitions.
  Witness w;
  std::function<void(size_t)> emit = [&](size_t node) {
    const Node& n = nodes[node];
    const size_t start = w.walk.size();
    if (n.extra > 0) w.cycles.push_back(CycleInsertion{start, n.edges, n.extra});
    size_t child = 0;
    for (size_t i = 0; i <= n.edges.size(); ++i) {
      for (; child < n.children.size() && n.children[child].first == i; ++child) emit(n.children[child].second);
      if (i < n.edges.size()) w.walk.push_back(n.edges[i]);
    }
  };
  for (auto& n : nodes)
    std::stable_sort(n.children.begin(), n.children.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
  emit(0);
  std::stable_sort(w.cycles.begin(), w.cycles.end(),
                   [](const CycleInsertion& a, const CycleInsertion& b) { return a.position < b.position; });
  return w;
}

}  // namespace footlab::automata
