#pragma once
// The RRT variant of Algorithm 3 (§5.2): a tree of support-foot states, grown by one random
// transition per extension from the nearest state (Euclidean on (x, y), orientations ignored) of
// a uniform random sample of the floor. Alternating: the nearest state is taken among the
// left-support states at even iterations and the right-support ones at odd iterations, with one
// nanoflann kd-tree per support foot. Global: among all states (one kd-tree), the variant of
// Fig. 5.4 (left) that the alternation fixes.
//
// Stop rule ("close enough to the goal and path short enough", §5.2, our heuristic): a new state
// whose sole centre is in the goal disk, reached in at most
//   ceil(path_factor * max(1, (|start - goal| - radius) / reach))
// steps, where reach is the largest |(x, y)| of a transition (so the bracket is a lower bound on
// the number of steps). Until then the search goes on; at the end of the budget the shortest
// goal-reaching branch found, if any, is the answer.
#include <memory>
#include <optional>
#include <vector>

#include "planners/discrete/planner.hpp"
#include "support/rng.hpp"

namespace footlab::planners::discrete {

// The stop rule's default constant. With factor 3 no run on the reconstructed Setup 2 stopped:
// the shortest branch after 700,000 checks still had 50 steps for a bound of 28.
inline constexpr double kDefaultPathFactor = 6.0;

struct RrtOptions {
  bool alternate = true;     // Algorithm 3; false: the global nearest neighbour of Fig. 5.4 (left)
  double path_factor = kDefaultPathFactor;  // the stop rule's constant
  std::uint64_t seed = 1;
};

class Rrt : public Planner {
 public:
  explicit Rrt(RrtOptions options);
  ~Rrt() override;
  std::string name() const override { return options_.alternate ? "rrt" : "rrt-global"; }
  // The stop rule's bound on the number of steps for the current problem.
  std::size_t step_bound() const { return step_bound_; }

 protected:
  void reset() override;
  bool step() override;
  std::optional<std::vector<std::size_t>> solution() const override;
  std::uint64_t stored_states() const override { return nodes_.size(); }

 private:
  struct Node {
    scene::Footprint state;
    std::int64_t parent = -1;
    std::size_t transition = 0, depth = 0;
  };
  struct Trees;
  void add(const Node& node);

  RrtOptions options_;
  std::vector<Node> nodes_;
  std::unique_ptr<Trees> trees_;
  std::optional<support::Rng> rng_;
  std::size_t step_bound_ = 0;
  std::optional<std::size_t> best_goal_;  // the goal-reaching node with the fewest steps
};

}  // namespace footlab::planners::discrete
