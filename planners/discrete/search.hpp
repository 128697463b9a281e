#pragma once
// A* and ARA* over the lattice of support-foot states (§5.3.1): a fixed cost of 1 per
// transition, the thesis's heuristic (|p - goal| - radius)^+ / reach (reach: the largest |(x, y)|
// of a transition, so that it never overestimates the number of steps) or the larger one of a
// distance field around the obstacles (distance_field.hpp), and duplicate states merged
// on a lattice of cells (cell_xy x cell_xy x cell_theta per support foot): a state reaching an
// occupied cell with a smaller cost takes over the cell (its footprint becomes the new one).
//
// A* (inflation 1, the thesis's comparison): stops as soon as a goal state is generated with a
// cost at most `stop_cost` (the thesis's "upper bound": we use the RRT's step bound), or when
// the goal is popped. ARA* (Likhachev et al. 2003, the planner of the ROS footstep_planner on
// SBPL): weighted A* with the inflations of `inflations` in decreasing order, reusing the search
// (states improved after being closed wait in INCONS), publishing a solution at the end of each
// inflation; anytime until the budget ends.
//
// A successor is checked only when it would improve its cell (a lower cost than the cell's), and
// each check is remembered by its state: the same search as checking all successors first, with
// about a quarter of the checks (Setup 1: 377k against 1.6M, the same plan).
//
// A plan is published only after its transitions are replayed from the start and each checked
// again (a reparented cell moves its footprint, so a branch below it may be stale); those checks
// are counted like the others. It is then checked exactly (first_invalid_step); when a transition
// fails, the checker refuses it from then on and the current inflation's search starts again.
//
// Budgets: one iteration of Termination::max_iterations is one step(), i.e. one state popped
// (and expanded unless it is in the goal) or the end of one inflation; a budget in iterations
// gives the same plan on any machine.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planners/discrete/distance_field.hpp"
#include "planners/discrete/planner.hpp"

namespace footlab::planners::discrete {

// The cost-to-go of a state: the thesis's Euclidean one, or the max of it and the distance
// field's bound (both admissible).
enum class Heuristic { euclidean, distance_field };
const char* to_string(Heuristic heuristic);
Heuristic parse_heuristic(const std::string& text, const std::string& where);  // InputError naming `where`

struct SearchOptions {
  double cell_xy = 0.025;        // m: half the model's grid step in x and y (0.05 m)
  double cell_theta_deg = 7.5;   // half the model's grid step in theta (15 degrees)
  std::vector<double> inflations{1.0};
  std::optional<double> stop_cost;  // A*: stop at the first goal generated within this cost
  Heuristic heuristic = Heuristic::euclidean;  // the thesis's; `plan discrete` defaults to distance_field
  // The field of the problem's scene and goal (distance_field); built by setup() if empty.
  std::shared_ptr<const DistanceField> field;
};

struct AnytimeRecord {
  double time_s = 0, cost = 0, inflation = 0;
};

class LatticeSearch : public Planner {
 public:
  LatticeSearch(std::string name, SearchOptions options);
  ~LatticeSearch() override;
  std::string name() const override { return name_; }
  // Every published solution: when, its cost, the inflation it was found with.
  const std::vector<AnytimeRecord>& published() const { return published_; }

 protected:
  void reset() override;
  bool step() override;
  std::optional<std::vector<std::size_t>> solution() const override;
  std::uint64_t stored_states() const override;

 private:
  struct Data;
  bool publish_if_valid(std::size_t goal_state);
  void restart();
  void begin_inflation();
  double heuristic(const scene::Footprint& f) const;
  std::string name_;
  SearchOptions options_;
  std::unique_ptr<Data> d_;
  std::vector<AnytimeRecord> published_;
};

// The thesis's A* with the RRT's stop bound, and ARA* with the inflations 3, 2.5, 2, 1.5, 1.2, 1.
SearchOptions astar_options(std::optional<double> stop_cost);
SearchOptions arastar_options();

}  // namespace footlab::planners::discrete
