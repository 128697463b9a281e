#include "planners/discrete/transition_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace footlab::planners::discrete {

scene::Step TransitionModel::step(std::size_t i, robot::Side support) const {
  const wpg::Placement& t = left[i];
  const double sign = support == robot::Side::left ? 1 : -1;
  return {t.x, sign * t.y, sign * t.yaw * 180 / std::numbers::pi};
}

double TransitionModel::reach() const {
  double r = 0;
  for (const wpg::Placement& t : left) r = std::max(r, std::hypot(t.x, t.y));
  return r;
}

}  // namespace footlab::planners::discrete
