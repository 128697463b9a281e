#pragma once
// The dynamic filter of Kajita et al. 2003 ("Biped walking pattern generation by using preview
// control of zero-moment point", §IV), for a sampled motion of the half-step generator: the
// pendulum of §4.2 has no legs, so the multibody ZMP of the robot that follows it strays from
// the pendulum's (docs/wpg.md: up to 76 mm on the longest strides, against sigma_ZD = 6 cm in
// f_sigma, eq. 3.3). The filter moves the waist horizontally by an offset Delta(t) from the
// pendulum's CoM so that the multibody ZMP follows the planned one:
//   Delta - h Delta'' = e,   e = (planned ZMP) - (multibody ZMP),  h = z_c / (z_c'' + g),
// the cart-table model of the error, solved over the whole motion in least squares, and
// iterated (the legs' IK and the multibody ZMP recomputed each time). Kajita's filter solves it
// causally by a second preview-control pass; footlab's motions are known in advance, so it is
// solved over the whole motion instead, with the motion's ends at rest: at each end Delta is the
// offset of static balance of that posture (the multibody CoM above the pendulum's) and Delta'
// is zero, so a filtered motion still starts and ends at rest.
// The feet are not moved; the waist's height and yaw are not changed.
#include <vector>

#include "planners/robot/body.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/json.hpp"

namespace footlab::planners::wpg {

struct DynamicFilterOptions {
  int iterations = 8;            // passes of (IK, multibody ZMP, least squares)
  double relaxation = 0.8;       // each pass applies this share of its correction
  double regularisation = 1e-4;  // weight of |Delta|^2 against the ZMP error (both in m^2)
  Margins margins;               // of f_sigma, which chooses the share of the offsets kept
};

struct DynamicFilterReport {
  double deviation_before = 0;  // max |planned ZMP - multibody ZMP| of the motion as given (m)
  double deviation_after = 0;   // the same for the filtered motion
  double max_offset = 0;        // max |Delta| (m)
  double scale = 1;             // the share of the filter's offsets kept (below 1: see filter_waist)
  int passes = 0;
  support::Json to_json() const;
};

// Filters the waist of `samples` (one motion at rest at both ends, sampled in time order, every
// sample reachable; otherwise they are left as they are, scale 0): sets each state's
// waist_offset and the joint angles by the IK. A pass that would take the waist out of the
// legs' reach is shortened. The offsets are then scaled by the share of 1, 3/4, 1/2, 1/4, 0
// that maximises f_sigma while keeping §5.1.1's criterion (reachable, no self-collision, within
// the joint limits): moving the waist trades the ZMP deviation for joint margins; `scale` says
// which share. 0 is the motion as given.
DynamicFilterReport filter_waist(const robot::Robot& robot, const robot::SelfCollision& collision,
                                 std::vector<Sample>& samples, const DynamicFilterOptions& options = {});

}  // namespace footlab::planners::wpg
