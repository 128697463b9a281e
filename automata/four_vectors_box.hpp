#pragma once
// Exhaustive breadth-first search over the allowed configurations inside the box S(radius)
// (App. B, cases 2-4: the finitely many paths before the first / after the last configuration
// outside the box). Forward from a source, or backward towards a target. Also the BFS baseline
// of the thm-2.3.2 claim (a box 4 times wider).
#include <cstdint>
#include <vector>

#include "automata/guarded.hpp"
#include "automata/uturn.hpp"

namespace footlab::automata {

class BoxSearch {
 public:
  // `start` must be inside the box and allowed. More than `max_nodes` box configurations is an
  // InputError naming `where`.
  BoxSearch(const Machine& machine, const Guards& guards, std::int64_t radius, bool forward,
            const Configuration& start, std::uint64_t max_nodes, const std::string& where);

  bool inside(const BigInt& x, const BigInt& y) const;
  bool visited(const Configuration& c) const;
  // Forward: a walk start -> c; backward: a walk c -> start (c visited).
  Path walk(const Configuration& c) const;

  // Forward: inside --t--> outside; backward: outside --t--> inside, with `inside` visited.
  struct Crossing {
    Configuration inside, outside;
    TransitionId transition;
  };
  const std::vector<Crossing>& crossings() const { return crossings_; }
  std::uint64_t visited_count() const { return visited_count_; }

 private:
  std::uint64_t index(const Configuration& c) const;
  Configuration configuration(std::uint64_t i) const;

  const Machine* machine_;
  std::int64_t radius_, width_;
  bool forward_;
  std::vector<std::uint32_t> parent_;  // 0 unvisited, kRoot the start, else transition + 1
  std::vector<Crossing> crossings_;
  std::uint64_t visited_count_ = 0;
};

}  // namespace footlab::automata
