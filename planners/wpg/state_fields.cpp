#include "planners/wpg/state_fields.hpp"

#include "planners/wpg/half_step.hpp"

namespace footlab::planners::wpg {

StateFields to_fields(const State& s) {
  StateFields x{s.com.x(), s.com.y(), s.com_velocity.x(), s.com_velocity.y(), s.com_acceleration.x(),
                s.com_acceleration.y(), s.zmp.x(), s.zmp.y(), s.waist_yaw};
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 4; ++j) x[field::foot + 4 * side + j] = s.foot[side][j], x[field::foot_velocity + 4 * side + j] = s.foot_velocity[side][j];
  x[field::waist_z] = s.waist_z;
  return x;
}

}  // namespace footlab::planners::wpg
