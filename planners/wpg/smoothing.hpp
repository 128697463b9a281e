#pragma once
// Smoothing a sequence of half-steps by overlaps (§4.2.2): the bounds on each overlap Delta,
// and the anytime dichotomy that finds a large acceptable Delta under a predicate.
#include <functional>
#include <limits>
#include <vector>

#include "planners/robot/body.hpp"
#include "planners/wpg/sequence.hpp"

namespace footlab::planners::wpg {

// Does the sequence satisfy the property on [t_begin, t_end]? (joint limits, self-collision,
// obstacles, ...)
using TrajectoryCheck = std::function<bool(const Sequence& seq, double t_begin, double t_end)>;

struct OverlapSearch {
  double delta = 0;       // the largest overlap found acceptable (0: the raw junction)
  double delta_max = 0;   // the bound searched below
  int evaluations = 0;    // predicate calls
  bool interrupted = false;
};

// §4.2.2: try delta_max; if rejected, bisect [0, delta_max] starting at delta_max / 2, keeping
// the largest accepted value. Anytime: `stop` (polled before every evaluation) or the
// evaluation budget ends the search with the best value so far; 0 (the raw sequence) is
// returned if nothing larger was accepted, so the result is never worse than the raw one.
OverlapSearch largest_acceptable_overlap(double delta_max, const std::function<bool(double)>& acceptable,
                                         int max_evaluations, const std::function<bool()>& stop = {});

// The swing foot between two half-steps with the same support stays at or above the ground,
// its speed at most robot.gait.max_swing_speed, and it moves horizontally (or turns) only when
// at least robot.gait.h_clear above the floor, on [t_begin, t_end] (checked at dt).
bool swing_foot_acceptable(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end);
// The same with another speed bound (m/s).
bool swing_foot_acceptable(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end,
                           double max_speed);
// The swing feet's largest speed on [t_begin, t_end] (at dt).
double max_swing_speed(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end);
// At least one foot on the ground at all times (a foot may lift only after the other has
// landed). Exact, from the landing and lift-off times.
bool ground_contact_acceptable(const robot::Robot& robot, const Sequence& seq);
// The ZMP at least robot.gait.zmp_margin inside the support polygon on [t_begin, t_end]
// (support_polygon.hpp; on the global dt grid).
bool zmp_support_acceptable(const robot::Robot& robot, const Sequence& seq, double t_begin, double t_end);
// IK reachable, no joint-limit violation, no self-collision along [t_begin, t_end].
TrajectoryCheck kinematic_check(const robot::Robot& robot, const robot::SelfCollision& collision);

// The upper bound on Delta_k (§4.2.2): T for downward -> upward; for upward -> downward, the
// largest Delta (by the same dichotomy) below T - (t2 - t1) - min_shift_gap - the two ZMP shifts
// at least min_shift_gap apart, Fig. 5.7, which also keeps the ZMP on the support foot until
// the swing foot has landed - for which swing_foot_acceptable holds, with the speed bound
// max_swing_speed or the raw pair's own peak speed, whichever is larger (the overlap must not
// make the swing faster, §4.2.2; a raw swing may already be faster than the bound).
double overlap_bound(const robot::Robot& robot, const Sequence& seq, std::size_t k, int max_evaluations = 30);

struct SmoothingOptions {
  int max_evaluations = 12;     // per overlap
  bool require_ground_contact = true;
  bool require_zmp_support = true;  // the ZMP inside the support polygon (zmp_support_acceptable)
  std::function<bool()> stop;   // interrupts the whole smoothing (anytime)
};
struct SmoothingResult {
  std::vector<OverlapSearch> searches;
  double raw_duration = 0, smoothed_duration = 0;
};

// One overlap of smooth(): Delta_k set to the largest acceptable value below min(its bound,
// max_delta), the overlaps after k being those of `seq` (raw, in smooth()). The replanner
// (§5.4) resmooths the overlaps a repair touched with it, max_delta keeping the change after
// the time the new motion can reach the controller.
OverlapSearch smooth_overlap(const robot::Robot& robot, Sequence& seq, std::size_t k, const TrajectoryCheck& check,
                             const SmoothingOptions& options = {},
                             double max_delta = std::numeric_limits<double>::infinity());

// Sets the overlaps one by one, left to right (§4.2.2), each the largest acceptable under
// `check` below its bound; the window checked is the part of the trajectory the overlap changes.
SmoothingResult smooth(const robot::Robot& robot, Sequence& seq, const TrajectoryCheck& check,
                       const SmoothingOptions& options = {});

}  // namespace footlab::planners::wpg
