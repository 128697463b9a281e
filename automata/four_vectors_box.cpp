#include "automata/four_vectors_box.hpp"

#include <algorithm>
#include <limits>

#include "support/error.hpp"

namespace footlab::automata {

namespace {
constexpr std::uint32_t kRoot = std::numeric_limits<std::uint32_t>::max();
}

BoxSearch::BoxSearch(const Machine& m, const Guards& guards, std::int64_t radius, bool forward,
                     const Configuration& start, std::uint64_t max_nodes, const std::string& where)
    : machine_(&m), radius_(radius), width_(2 * radius + 1), forward_(forward) {
  const double nodes = static_cast<double>(m.state_count()) * static_cast<double>(width_) * static_cast<double>(width_);
  if (nodes > static_cast<double>(max_nodes))
    throw InputError(where, "the box S(" + std::to_string(radius) + ") holds " + std::to_string(nodes) +
                                " configurations, more than the limit " + std::to_string(max_nodes));
  ensure(m.transition_count() < kRoot - 1, "BoxSearch: too many transitions");
  ensure(inside(start.x, start.y) && guards.allows(start), "BoxSearch: the start is outside the box or forbidden");
  parent_.assign(static_cast<std::size_t>(nodes), 0);
  std::vector<std::vector<TransitionId>> adjacency(m.state_count());
  for (TransitionId t = 0; t < m.transition_count(); ++t)
    adjacency[forward ? m.transition(t).from : m.transition(t).to].push_back(t);
  std::vector<std::uint64_t> queue{index(start)};
  parent_[queue[0]] = kRoot;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Configuration c = configuration(queue[head]);
    for (TransitionId t : adjacency[c.state]) {
      const Transition& tr = m.transition(t);
      const Configuration next = forward ? Configuration{tr.to, c.x + tr.dx, c.y + tr.dy}
                                         : Configuration{tr.from, c.x - tr.dx, c.y - tr.dy};
      if (!inside(next.x, next.y)) {
        crossings_.push_back(Crossing{c, next, t});
        continue;
      }
      if (!guards.allows(next)) continue;
      const std::uint64_t i = index(next);
      if (parent_[i]) continue;
      parent_[i] = static_cast<std::uint32_t>(t + 1);
      queue.push_back(i);
    }
  }
  visited_count_ = queue.size();
}

bool BoxSearch::inside(const BigInt& x, const BigInt& y) const { return abs(x) <= radius_ && abs(y) <= radius_; }

std::uint64_t BoxSearch::index(const Configuration& c) const {
  return (c.state * static_cast<std::uint64_t>(width_) + static_cast<std::uint64_t>(c.x.get_si() + radius_)) *
             static_cast<std::uint64_t>(width_) +
         static_cast<std::uint64_t>(c.y.get_si() + radius_);
}

Configuration BoxSearch::configuration(std::uint64_t i) const {
  const std::uint64_t w = static_cast<std::uint64_t>(width_);
  const std::int64_t y = static_cast<std::int64_t>(i % w) - radius_;
  const std::int64_t x = static_cast<std::int64_t>((i / w) % w) - radius_;
  return Configuration{static_cast<StateId>(i / (w * w)), x, y};
}

bool BoxSearch::visited(const Configuration& c) const { return inside(c.x, c.y) && parent_[index(c)] != 0; }

Path BoxSearch::walk(const Configuration& c) const {
  ensure(visited(c), "BoxSearch::walk: configuration not visited");
  Path p;
  Configuration at = c;
  for (std::uint32_t e = parent_[index(at)]; e != kRoot; e = parent_[index(at)]) {
    const Transition& tr = machine_->transition(e - 1);
    p.push_back(e - 1);
    at = forward_ ? Configuration{tr.from, at.x - tr.dx, at.y - tr.dy} : Configuration{tr.to, at.x + tr.dx, at.y + tr.dy};
  }
  if (forward_) std::reverse(p.begin(), p.end());
  return p;
}

}  // namespace footlab::automata
