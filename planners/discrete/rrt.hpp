#pragma once
// The RRT variant of Algorithm 3 (§5.2): a tree of support-foot states, grown by one random
// transition per extension from the nearest state (Euclidean on (x, y), orientations ignored) of
// a uniform random sample of the floor. Alternating: the nearest state is taken among the
// left-support states at even iterations and the right-support ones at odd iterations, with one
// nanoflann kd-tree per support foot. Global: among all states (one kd-tree), the variant of
// Fig. 5.4 (left) that the alternation fixes.
//
// Every goal-reaching branch is checked exactly before it counts (first_invalid_step, the lazy
// validation of OMPL's lazy planners): a transition that fails is refused by the checker from
// then on, and the node it reached is removed from the tree with everything grown from it.
//
// Stop rule ("close enough to the goal and path short enough", §5.2, our heuristic): a verified
// branch whose last sole centre is in the goal disk, with at most
//   ceil(path_factor * max(1, (|start - goal| - radius) / reach))
// steps, where reach is the largest |(x, y)| of a transition (so the bracket is a lower bound on
// the number of steps). Until then the search goes on; at the end of the budget the shortest
// verified goal-reaching branch found, if any, is the answer.
//
// With shortening (the default), the stop rule is strict: the tree stops growing at its first
// verified branch to the goal, and the rest of the budget shortens it (shortening.hpp) until
// nothing shorter is found; the thesis's rule (path_factor) applies without shortening.
#include <memory>
#include <optional>
#include <vector>

#include "planners/discrete/planner.hpp"
#include "planners/discrete/shortening.hpp"
#include "support/rng.hpp"

namespace footlab::planners::discrete {

// The stop rule's default constant. With factor 3 no run on the reconstructed Setup 2 stopped:
// the shortest branch after 700,000 checks still had 50 steps for a bound of 28.
inline constexpr double kDefaultPathFactor = 6.0;

struct RrtOptions {
  bool alternate = true;     // Algorithm 3; false: the global nearest neighbour of Fig. 5.4 (left)
  double path_factor = kDefaultPathFactor;  // the stop rule's constant (without shortening)
  std::uint64_t seed = 1;
  bool shorten = true;                      // the strict stop rule, then shortening.hpp
  double turn_weight = ShorteningOptions{}.turn_weight;  // of the shortening's straightening
  // The problem's floor for the shortening's order (ShorteningOptions::floor); built if empty.
  std::shared_ptr<const DistanceField> floor;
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
    std::uint32_t cloud_index = 0;  // in its kd-tree's cloud
    bool verified = false, removed = false;
  };
  struct Trees;
  void add(const Node& node);
  // Checks the branch to goal node `id` exactly from the root; false (and the failing node's
  // subtree removed) if a transition fails.
  bool verify_branch(std::uint32_t id);
  void remove_subtree(std::uint32_t id);
  std::vector<std::size_t> branch(std::uint32_t id) const;

  RrtOptions options_;
  std::vector<Node> nodes_;
  std::unique_ptr<Trees> trees_;
  std::optional<support::Rng> rng_;
  std::size_t step_bound_ = 0;
  std::vector<std::vector<std::uint32_t>> children_;
  std::optional<std::size_t> best_goal_;  // the verified goal-reaching node with the fewest steps
  std::unique_ptr<PlanShortener> shortener_;
};

}  // namespace footlab::planners::discrete
