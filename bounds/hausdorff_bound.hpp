#pragma once
// Theorem 4.3.2 (§4.3.4), eq. (4.55): a bound on the Hausdorff distance between the swept
// volumes of the half-steps with inputs (SF_x, SF_y, SF_theta) and (SF_x + dx, SF_y + dy,
// SF_theta + dtheta):
//   sqrt(dx^2 + dy^2)/2 + Omega + B(sqrt(dx^2 + dy^2) + Omega, |dtheta|/2),
//   Omega = 2 sin(|dtheta|/4) r_max,
// with B the bound of Theorem 4.3.1.
#include "bounds/leg_bound.hpp"

namespace footlab::bounds {

struct HausdorffBound {
  double bound = 0;       // metres (meaningless unless leg.valid)
  double com_shift = 0;   // sqrt(dx^2 + dy^2)/2, by (4.41), (4.42)
  double omega = 0;       // 2 sin(|dtheta|/4) r_max: the waist rotation by at most |dtheta|/2
  double leg_dL = 0;      // sqrt(dx^2 + dy^2) + Omega: the change of a foot relative to its hip
  double leg_dtheta = 0;  // |dtheta|/2: the change of a foot's orientation relative to the waist
  LegBound leg;           // Theorem 4.3.1 at (leg_dL, leg_dtheta)
  bool valid() const { return leg.valid; }
};

HausdorffBound hausdorff_bound(const LegBoundModel& model, double dx, double dy, double dtheta);

// The bound alone, +infinity when an assumption of the proof fails (the covering search's
// objective: an invalid shape is never chosen).
double hausdorff_bound_value(const LegBoundModel& model, double dx, double dy, double dtheta);

}  // namespace footlab::bounds
