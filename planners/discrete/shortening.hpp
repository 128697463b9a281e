#pragma once
// Anytime shortening of a plan. The thesis's RRT plans are "not really optimal in terms of
// number of steps" (end of §5.4); the RRT's first plan is a corridor through the scene's free
// space, and the shortest plan in that corridor is found by a search over the transition model
// that never leaves it: a weighted A* (fixed cost 1 per transition) over the lattice of
// lattice_cell.hpp, restricted to the footprints whose sole centre lies in the tube (a 5 cm cell
// whose centre is within `tube` of the plan's polyline of sole centres), with lazy edge evaluation (an edge is checked when it is
// popped, not when it is pushed: one check per pop, as in Lazy Weighted A*). Its order is the
// distance to the goal inside the tube over the longest advance (a grid Dijkstra over the tube's
// floor: not beyond the bounds nor through what no sole centre crosses, at a higher cost over a
// hole), which follows the corridor; it is pruned by the plan to beat with the Euclidean bound of §5.3.1,
// (|p - goal| - radius)+ / reach, which never overestimates: g + 1 + h must leave room for one
// step less.
//
// Rounds: a plan found is checked exactly (first_invalid_step), becomes the best, and the next
// round searches the tube around it; a round that finds nothing shorter within its pops doubles
// the tube, up to `max_tube`; then the shortening is done. A plan is only ever replaced by a verified one with
// fewer steps, so the result is never worse than the plan it started from.
#include <memory>
#include <optional>
#include <vector>

#include "planners/discrete/distance_field.hpp"
#include "planners/discrete/lattice_cell.hpp"
#include "planners/discrete/planner.hpp"

namespace footlab::planners::discrete {

struct ShorteningOptions {
  double tube = 0.3;       // m: the first tube's radius around the plan
  double max_tube = 0.6;   // m: the widest tube tried
  double inflation = 3.0;  // of the heuristic in the tube's search
  // A round gives up after this many pops per step of the plan to beat (each pop is one check):
  // the last steps saved cost the most, and a search that cannot beat the plan would otherwise
  // exhaust the tube.
  std::size_t pops_per_step = 300;
  LatticeCells cells;
  // What no sole centre crosses (tall boxes, the cores of wide holes) and where none stands (in
  // a hole), for the tube's order; built from the problem when not given (one per scene and goal
  // serves every plan).
  std::shared_ptr<const DistanceField> floor;
};

class PlanShortener {
 public:
  PlanShortener(const ProblemDefinition& problem, std::vector<std::size_t> plan, ShorteningOptions options = {});
  ~PlanShortener();
  // One unit of work (a pop of the current round's search); false when the shortening is done.
  // Returns true and sets improved() when this step produced a shorter verified plan.
  bool step();
  bool improved() const { return improved_; }
  const std::vector<std::size_t>& best() const { return best_; }
  std::size_t rounds() const { return rounds_; }

 private:
  struct Search;
  void begin_round();
  // Pushes the edges out of state `id` (`plan_step`: its index in the plan if it is one of the
  // plan's own states, -1 otherwise).
  void expand(std::uint32_t id, std::int32_t plan_step);
  bool in_tube(double x, double y) const;
  // The weight of a cell of the tube's order (TubeField): 0 outside the tube or the floor's
  // bounds and where floor->blocked, kOverHoleWeight over a hole, 1 elsewhere.
  double tube_weight(double x, double y) const;
  bool finish_round(std::optional<std::vector<std::size_t>> found);

  ProblemDefinition problem_;
  ShorteningOptions options_;
  std::vector<std::size_t> best_;
  std::vector<Eigen::Vector2d> polyline_;  // the best plan's sole centres
  double tube_;
  std::shared_ptr<const DistanceField> floor_;
  std::unique_ptr<Search> search_;
  std::size_t rounds_ = 0;
  bool improved_ = false, done_ = false;
};

}  // namespace footlab::planners::discrete
