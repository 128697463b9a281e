#include "bounds/hausdorff_bound.hpp"

#include <cmath>
#include <limits>

namespace footlab::bounds {

HausdorffBound hausdorff_bound(const LegBoundModel& model, double dx, double dy, double dtheta) {
  HausdorffBound h;
  const double planar = std::sqrt(dx * dx + dy * dy);  // (not hypot: offsets are far from overflow, and hypot is slow)
  const double t = std::fabs(dtheta);
  h.com_shift = planar / 2;
  h.omega = 2 * std::sin(t / 4) * model.constants.p.r_max;
  h.leg_dL = planar + h.omega;
  h.leg_dtheta = t / 2;
  h.leg = leg_bound(model, h.leg_dL, h.leg_dtheta);
  h.bound = h.com_shift + h.omega + h.leg.bound;  // (4.55)
  return h;
}

double hausdorff_bound_value(const LegBoundModel& model, double dx, double dy, double dtheta) {
  const HausdorffBound h = hausdorff_bound(model, dx, dy, dtheta);
  return h.valid() ? h.bound : std::numeric_limits<double>::infinity();
}

}  // namespace footlab::bounds
