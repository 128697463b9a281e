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
// the tube, up to `max_tube`. Then the plan is straightened: a round searches the first tube
// again for a plan of a lower cost steps + turn_weight * turn (TransitionModel::turn summed over
// the plan), lower by at least turn_weight * min_turn_gain, as long as it finds one; then the
// shortening is done. A transition checked in one round is not checked again in another.
// The turn is in the cost as the angle difference is in the step cost of graph-search footstep
// planners (the diff_angle_cost of Hornung et al.'s footstep_planner), for a reason of the half-steps: the swing foot passes the via point parallel to the support foot
// (§4.2.1), so each landing's turn is made twice, and a plan of toe-out steps swings the feet and
// the waist back and forth, a yaw moment the stance foot's friction does not hold at these
// strides (docs/simulation.md). A plan is only ever replaced by a verified one with fewer steps,
// or of a lower cost in the straightening, which may add a step to save 1 / turn_weight rad.
#include <memory>
#include <optional>
#include <vector>

#include "planners/discrete/distance_field.hpp"
#include "planners/discrete/exact_edge.hpp"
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
  // The straightening: the steps a radian of turn costs (0: no straightening; 1: a step for
  // 57 deg), the least gain in turn a plan must make (rad; one 15 deg grid step of the model), the
  // largest turn of a transition it adds (rad; the plan's own may turn more), and its pops per
  // step of the plan, in the first tube only (docs/discrete.md: 300 pops and both tubes save
  // 11 % more turn for 44 % more checks).
  double turn_weight = 1;
  double min_turn_gain = 0.2617993877991494;
  double straightening_max_turn = 0.2617993877991494;
  std::size_t straightening_pops_per_step = 100;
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
  // Returns true and sets improved() when this step produced a shorter (or straighter) verified plan.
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
  // The collision checks' verdicts of every round, by exact footprint and transition: a round
  // that searches a tube again (wider, or to straighten) does not check an edge twice.
  ExactEdgeMap<bool> checked_;
  std::size_t rounds_ = 0;
  double best_turn_ = 0;       // the best plan's turn (rad)
  bool straightening_ = false;  // searching for as many steps that turn less
  bool improved_ = false, done_ = false;
};

}  // namespace footlab::planners::discrete
