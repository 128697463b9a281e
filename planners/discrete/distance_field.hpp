#pragma once
// The heuristic §5.3.1 names as the better one, "derived from a mobile robot planner that looks
// for continuous paths": a grid Dijkstra over the floor from the goal disk, around what a sole
// centre cannot cross, turned into a lower bound on the number of steps. Built once per scene
// and goal.
//
// Why it never overestimates (the fewest steps to the goal from a state). Follow one foot F (the
// one whose landing ends the plan). In every transition F makes one straight half-swing in
// (x, y) (§4.2.1, (4.24)-(4.25): x and y ramp over the same span): down from the via point
// (0, +-via_y) of the support frame to its landing, or up from the floor to the via point of the
// new support. So from a state, F's sole centre travels to the goal disk along a continuous path
// of n half-swings, falls and rises in turn, each at most the model's longest of its kind: from
// the support foot's centre (n even: n / 2 rises and n / 2 falls) or from the swing foot's via
// point (n odd: one fall more). Its height never exceeds the highest via point of the model, and
// its foot box always contains the disk of radius `sole_radius` about it. The field blocks only
// (x, y) that such a path surely cannot cross:
//  - a box standing on the floor (bottom below the foot box's top, plus the collision margin)
//    whose top is higher than the highest via point minus the margin: the foot box would meet
//    it (or come closer than the margin) wherever the sole centre is within `sole_radius` of its
//    outline; boxes floating higher, and boxes low enough to step over, are not blocked;
//  - the core of a hole: the points deeper than `hole_core_depth` inside the hole grown by
//    `sole_radius` (a landing sole never meets a hole, so every point of a half-swing of length at
//    most l is within min(l, (l + via_y) / 2) of a point a sole centre may stand on).
// A grid cell is blocked only if all of it is (the test at its centre with half its diagonal to
// spare), so a path that avoids the blocked set avoids the blocked cells' interiors. Among these
// cells (squares: polygonal obstacles) the shortest paths are exact, not grid paths (a grid
// Dijkstra overestimates by up to 8 % with 8 neighbours, more near obstacles): they bend only at
// the blocked cells' corners, so a Dijkstra over the visibility graph of those corners gives each
// corner's shortest path to the goal's centre, and each free cell's centre takes the shortest of
// its visible continuations (the goal disk's cells are left free, so a path to the disk is at
// most `radius` shorter than one to its centre). A point p of a free cell of centre c: L(p) >=
// d(c) - |p - c| - radius >= d(c) - h sqrt(2) / 2 - radius (the segment p-c stays in the cell).
// The steps are then at least 2 ceil(L / (rise + fall)) for the support foot and 1 + 2 ceil((L -
// fall)+ / (rise + fall)) for the swing foot, the smaller of the two; and at least the thesis's
// (|p - goal| - radius)+ / reach (the support foot's centre moves at most `reach` per step): the
// heuristic takes the larger.
#include <cstdint>
#include <memory>
#include <vector>

#include "planners/discrete/swept_direct.hpp"
#include "planners/discrete/transition_model.hpp"
#include "planners/scene/scene.hpp"

namespace footlab::planners::discrete {

// The longest straight (x, y) moves of a sole centre in one half-swing of the model: down from the
// via point of the support frame to the landing, and up from the support to the via point of the
// landed foot (via_y: the gait's |SF_y(T)|).
struct HalfSwings {
  double fall = 0, rise = 0;  // m
};
HalfSwings longest_half_swings(const TransitionModel& model, double via_y);
// The highest via point of the model's swings (the sole's highest point during any step).
double highest_swing(const TransitionModel& model);

struct DistanceFieldOptions {
  double cell = 0.025;   // m
  double margin = kThesisMargin;  // m: the clearance the collision check demands
};

class DistanceField {
 public:
  DistanceField(const scene::Scene& scene, const robot::Robot& robot, const TransitionModel& model,
                DistanceFieldOptions options = {});

  // A lower bound on the length of any path of a sole centre from (x, y) to the goal disk that
  // avoids the blocked cells (m); infinity if none exists; 0 outside the grid or in a blocked cell
  // (no foot stands there).
  double path_lower_bound(double x, double y) const;
  // The lower bound on the steps from a state whose support foot is `support` (with the other foot
  // at the via point), from both feet's path_lower_bound (see above); infinity if neither foot can
  // reach the goal.
  double steps_lower_bound(const scene::Footprint& support) const;

  bool blocked(double x, double y) const;
  // Whether the centre of the cell of (x, y) lies in a hole (no sole centre stands there; a
  // half-swing may pass over it).
  bool in_hole(double x, double y) const;
  std::size_t width() const { return nx_; }
  std::size_t height() const { return ny_; }
  std::size_t blocked_cells() const;
  double cell() const { return h_; }
  const HalfSwings& half_swings() const { return swings_; }
  double highest_swing_m() const { return highest_; }
  double sole_radius() const { return sole_radius_; }
  double hole_core_depth() const { return hole_core_; }
  // The shortest path from the centre of the cell containing (x, y) to the goal's centre among
  // the blocked cells (m; infinity: blocked, outside or cut off): what the bounds are derived from.
  double cell_distance(double x, double y) const;
  std::size_t corners() const { return corners_.size(); }

 private:
  std::int64_t index(double x, double y) const;  // -1 outside
  void block_boxes(const scene::Scene& scene, const robot::Robot& robot, double margin);
  void block_holes(const scene::Scene& scene);
  void compute_geodesics(const scene::Goal& goal);
  bool visible(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  double h_ = 0.025, x0_ = 0, y0_ = 0;
  std::size_t nx_ = 0, ny_ = 0;
  HalfSwings swings_;
  double highest_ = 0, sole_radius_ = 0, hole_core_ = 0, via_y_ = 0, goal_radius_ = 0;
  std::vector<std::uint8_t> blocked_, in_hole_;
  std::vector<Eigen::Vector2d> corners_;  // where shortest paths may bend
  std::vector<double> corner_distance_;   // their shortest paths to the goal's centre
  std::vector<double> distance_;          // each cell centre's, infinity if blocked or cut off
};

}  // namespace footlab::planners::discrete
