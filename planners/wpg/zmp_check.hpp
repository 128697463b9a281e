#pragma once
// Checks of eq. (4.23) on a sequence: the ZMP of the smoothed trajectory is Z(CoM) =
// CoM - (z_c/g) CoM''. Analytically (CoM'' from the closed form (4.4)) and by finite
// differences of CoM positions sampled at step h.
#include "planners/wpg/sequence.hpp"

namespace footlab::planners::wpg {

struct ZmpIdentityCheck {
  double max_analytic_error = 0;  // max |p - Z(x)| with x'' analytic (m)
  double max_fd_error = 0;        // max |p - Z(x)| with x'' by finite differences (m)
  std::size_t points = 0;
  std::size_t one_sided = 0;      // samples near a breakpoint, where the stencil is one-sided
  double max_velocity_jump = 0;   // largest jump of CoM' at a breakpoint (the neglected x'(0), x'(T))
};

// Samples [0, duration] at step h. Where a breakpoint (a half-step starting or ending, where
// CoM' jumps by the neglected x'(0) or x'(T) of §4.2.1) falls inside the central stencil, a
// one-sided 4-point stencil on the sample's own side is used; `one_sided_near_breaks` false
// uses the central stencil everywhere (to show the effect of the jumps).
ZmpIdentityCheck check_zmp_identity(const Sequence& seq, const Pendulum& pendulum, double h,
                                    bool one_sided_near_breaks = true);

}  // namespace footlab::planners::wpg
