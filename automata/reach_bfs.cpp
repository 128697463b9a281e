#include "automata/reach_bfs.hpp"

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "support/error.hpp"

namespace footlab::automata {

ReachResult reach_bfs(const Machine& m, const Configuration& source, const Configuration& target, std::int64_t box,
                      std::uint64_t max_configurations) {
  if (box < 0 || box > (std::int64_t{1} << 20)) throw InputError("--box", "expected 0 <= R <= 2^20");
  ReachResult result;
  result.stats.method = "bfs";
  const BigInt tx = target.x - source.x, ty = target.y - source.y;
  if (abs(tx) > box || abs(ty) > box) return result;  // the target is outside the box
  // Transitions that fit in the box, with weights as machine integers (relative coordinates).
  struct Step {
    TransitionId id;
    std::int64_t dx, dy;
    StateId to;
  };
  std::vector<std::vector<Step>> steps(m.state_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    if (abs(tr.dx) <= 2 * box && abs(tr.dy) <= 2 * box)
      steps[tr.from].push_back(Step{t, support::to_int64(tr.dx), support::to_int64(tr.dy), tr.to});
  }
  const std::uint64_t width = 2 * static_cast<std::uint64_t>(box) + 1;
  auto key = [&](StateId q, std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(q) * width + static_cast<std::uint64_t>(x + box)) * width +
           static_cast<std::uint64_t>(y + box);
  };
  struct Node {
    StateId q;
    std::int64_t x, y;
  };
  // Parent transition of every stored configuration (-1 at the source).
  std::unordered_map<std::uint64_t, long> parent;
  std::vector<Node> queue{{source.state, 0, 0}};
  parent.emplace(key(source.state, 0, 0), -1);
  const Node goal{target.state, support::to_int64(tx), support::to_int64(ty)};
  const std::uint64_t goal_key = key(goal.q, goal.x, goal.y);
  // Def. 2.2.1 asks for a finite sequence of transitions; the empty sequence is one, so the
  // source reaches itself (the smt engine agrees: the zero flow).
  bool found = goal_key == key(source.state, 0, 0);
  for (size_t head = 0; head < queue.size() && !found; ++head) {
    const Node node = queue[head];
    for (const Step& s : steps[node.q]) {
      const std::int64_t x = node.x + s.dx, y = node.y + s.dy;
      if (x < -box || x > box || y < -box || y > box) continue;
      const std::uint64_t k = key(s.to, x, y);
      if (!parent.emplace(k, static_cast<long>(s.id)).second) continue;
      if (parent.size() > max_configurations)
        throw InputError("--box", "more than " + std::to_string(max_configurations) +
                                      " configurations in the box: choose a smaller R");
      if (k == goal_key) {
        found = true;
        break;
      }
      queue.push_back(Node{s.to, x, y});
    }
  }
  result.stats.configurations = parent.size();
  if (!found) return result;
  Witness w;
  for (Node at = goal; !(at.q == source.state && at.x == 0 && at.y == 0);) {
    const long t = parent.at(key(at.q, at.x, at.y));
    ensure(t >= 0, "reach_bfs: broken parent chain");
    const Transition& tr = m.transition(static_cast<TransitionId>(t));
    w.walk.push_back(static_cast<TransitionId>(t));
    at = Node{tr.from, at.x - support::to_int64(tr.dx), at.y - support::to_int64(tr.dy)};
  }
  std::reverse(w.walk.begin(), w.walk.end());
  result.reachable = true;
  result.witness = std::move(w);
  return result;
}

}  // namespace footlab::automata
