#include "planners/wpg/state_fields.hpp"

#include "planners/wpg/half_step.hpp"

namespace footlab::planners::wpg {

StateFields to_fields(const State& s) {
  StateFields x{s.com.x(), s.com.y(), s.com_velocity.x(), s.com_velocity.y(), s.com_acceleration.x(),
                s.com_acceleration.y(), s.zmp.x(), s.zmp.y(), s.waist_yaw};
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 4; ++j) x[field::foot + 4 * side + j] = s.foot[side][j], x[field::foot_velocity + 4 * side + j] = s.foot_velocity[side][j];
  return x;
}

void from_fields(const double* x, std::size_t stride, State& s) {
  auto at = [&](int f) { return x[static_cast<std::size_t>(f) * stride]; };
  s.com = {at(field::com_x), at(field::com_y)};
  s.com_velocity = {at(field::com_vx), at(field::com_vy)};
  s.com_acceleration = {at(field::com_ax), at(field::com_ay)};
  s.zmp = {at(field::zmp_x), at(field::zmp_y)};
  s.waist_yaw = at(field::waist_yaw);
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 4; ++j)
      s.foot[side][j] = at(field::foot + 4 * side + j), s.foot_velocity[side][j] = at(field::foot_velocity + 4 * side + j);
}

}  // namespace footlab::planners::wpg
