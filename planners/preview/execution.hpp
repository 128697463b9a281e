#pragma once
// The execution generator: footlab's walks (STEPS.json, a plan's steps) at the speed of a
// dynamic gait. The ZMP reference of execution_timeline (on the support sole's centre in single
// support, a C^2 shift F of §4.3.2 between the soles' centres in double support) is tracked by the
// cart-table preview controller (Kajita et al. 2003) on each horizontal axis, so that the CoM
// moves through every phase instead of stopping above the support foot as the half-steps of
// §4.2.1 do. The swing foot rises vertically to h_clear, moves horizontally (x, y, yaw by F) only
// at h_clear or higher, at its via-point height SF_z (per step, steps.swing_heights), and lands
// vertically. Over the last phase (timing.settle, the via-point posture on the last support
// foot) the CoM comes to rest on the sole's centre by the degree-7 polynomial that continues the
// controller's position, velocity, acceleration and jerk and ends with all three derivatives 0
// (the at-rest family of §4.2.1 with a moving start), so the walk ends exactly at rest instead of
// converging to it. The waist is at one height over the whole walk: the gait's waist_height, lowered
// just enough for every leg at every sample to keep its knee bent by knee_min_deg (the test of
// wpg::highest_waist), so the cart-table at z_c - drop is the CoM's pendulum at every instant and
// the ZMP column is its ZMP, p = c - (z_c - drop) c'' / g, exactly. The samples are wpg::Samples
// with the joint angles of the flat-foot IK, so TRAJ.csv, the checks of a walk and the motion
// checks of a plan apply unchanged.
#include <vector>

#include "planners/preview/cart_table.hpp"
#include "planners/preview/execution_timeline.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::preview {

struct ExecutionParameters {
  ExecutionTiming timing;
  // Qe and the 1.6 s preview of Kajita et al. 2003; R ten times theirs (1e-6), which smooths the
  // jerk: with theirs a 0.2 s double support puts the CoM's snap where the 5 ms central difference
  // misses the ZMP by 2.7e-4 m, with 1e-5 by 1.3e-4 m (docs/wpg.md "Speed").
  ControllerWeights weights{1.0, 1e-5, 1.6};
  double dt = 0.005;                          // s: the controller's period and the sampling step
  double soft_start = 0.2;                    // s: the controller's jerk rises from 0 over this (cart_table.hpp)
  // Where the ZMP comes closer than the gait's zmp_margin to the support polygon's edge, the
  // phase it is in is lengthened by this much and the walk generated again, at most
  // max_lengthenings times (a wide first step needs a slower start, a wide shift a longer one);
  // before that, in as many rounds, every swing whose foot would pass the gait's max_swing_speed.
  double lengthening = 0.1;  // s
  int max_lengthenings = 10;
};

struct Execution {
  Timeline timeline;
  std::vector<wpg::Sample> samples;                 // state.zmp: the cart-table ZMP
  std::vector<Eigen::Vector2d> zmp_reference;       // per sample
  double waist_z = 0, waist_drop = 0, cart_height = 0;  // the waist's height, its drop, the pendulum's z
  double duration = 0;                              // s: the last sample's time
  double lengthened = 0;                            // s added to the timing's phases (ZMP margin, swing speed)
  bool all_reachable = true;
  double seconds_per_step(std::size_t steps) const { return duration / static_cast<double>(steps); }
};

class ExecutionGenerator {
 public:
  ExecutionGenerator(const robot::Robot& robot, ExecutionParameters parameters = {});
  const ExecutionParameters& parameters() const { return parameters_; }
  Execution generate(const wpg::StepsFile& steps) const;

 private:
  Execution pendulum(const Timeline& timeline) const;
  const robot::Robot& robot_;
  ExecutionParameters parameters_;
};

}  // namespace footlab::planners::preview
