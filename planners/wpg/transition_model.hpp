#pragma once
// The transition model of §5.1.1: the transitions <Q_left, (x, y, theta), Q_right> of a regular
// grid over the box B_l whose full trajectory (downward then upward half-step, sampled) stays
// reachable, within the joint limits and free of self-collision. The right-foot model follows
// by the symmetry (x, -y, -theta).
#include <vector>

#include "planners/robot/body.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/half_step.hpp"
#include "support/json.hpp"

namespace footlab::planners::wpg {

struct GridAxis {
  double lo = 0, hi = 0;
  int count = 1;
  double value(int i) const { return count == 1 ? lo : lo + (hi - lo) * i / (count - 1); }
};

// Defaults: the box B_l of §5.1.1 with 15 x 8 x 5 points (theta in degrees).
struct TransitionGrid {
  GridAxis x{-0.35, 0.35, 15}, y{-0.37, -0.02, 8}, theta_deg{-30, 30, 5};
  std::size_t size() const { return static_cast<std::size_t>(x.count) * y.count * theta_deg.count; }
  Placement point(std::size_t index) const;  // x fastest, then y, then theta
  support::Json to_json() const;
};

struct TransitionVerdict {
  Placement step;  // yaw in radians
  // The via-point heights of the swing that comes down (downward half-step) and of the one that
  // rises (upward half-step): SF_z(T) of Q_left and of Q_right.
  double down_height = 0, up_height = 0;
  bool reachable = true;
  double min_self_distance = 0, min_joint_margin = 0;  // minima up to the first violation
  double min_zmp_margin = 0;  // the ZMP's smallest distance inside the support polygon (m)
  bool kept = false;          // reachable, free, within the limits, ZMP >= gait.zmp_margin inside
};

// One transition with the left foot as support, sampled at the gait's sample_dt. Beyond the
// criteria of §5.1.1 a kept transition has its ZMP at least gait.zmp_margin inside the support
// polygon at every sample, so that every transition of the model can be executed as it is.
// Heights <= 0 stand for the gait's via_z.
TransitionVerdict evaluate_transition(const robot::Robot& robot, const robot::SelfCollision& collision,
                                      const Placement& step, double down_height = 0, double up_height = 0);

// f_sigma of §3.1, eq. (3.3), with its margins, along the same sampled trajectory (the whole of
// it): Ch. 3's step feasibility, stricter than §5.1.1's criterion (2.5 cm from self-collision, 3
// degrees from the joint limits, the multibody ZMP near the reference). With `filtered`, of the
// trajectory after the dynamic filter (dynamic_filter.hpp) has moved its waist.
Feasibility transition_feasibility(const robot::Robot& robot, const robot::SelfCollision& collision,
                                   const TransitionVerdict& transition, const Margins& margins = {},
                                   bool filtered = false);
// Every grid point at the gait's via_z (all_heights false), or at every pair (down, up) of the
// gait's swing_heights: grid point i, pair (a, b) at index (i * H + a) * H + b.
std::vector<TransitionVerdict> evaluate_grid(const robot::Robot& robot, const TransitionGrid& grid, int jobs,
                                             bool progress, bool all_heights = false);

// {"left": [[x, y, theta_deg], ...], "right": [...], "grid": ..., "robot": ..., "counts": ...}:
// "left" holds the points kept at the gait's via_z; verdicts of every height pair add "swings":
// {"heights": [...], "left": [[x, y, theta_deg, down_height, up_height], ...], "right": ...,
// "kept": {"a->b": count, ...}}.
support::Json model_json(const robot::Robot& robot, const TransitionGrid& grid,
                         const std::vector<TransitionVerdict>& verdicts);

}  // namespace footlab::planners::wpg
