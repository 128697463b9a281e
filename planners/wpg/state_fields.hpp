#pragma once
// The 26 numbers of a State (half_step.hpp) as fields, for evaluating the time functions of
// many samples at once, field by field (structure of arrays): a block of up to 64 samples
// (StateBlock: a half-step's terms, a sequence's states, the IK's inputs; sampling.cpp runs the
// time functions, the IK and the output block by block). Writing fields into a State and
// reading them back gives the same bits.
#include <array>
#include <cstddef>

namespace footlab::planners::wpg {

struct State;

namespace field {
enum : int {
  com_x, com_y, com_vx, com_vy, com_ax, com_ay, zmp_x, zmp_y, waist_yaw,
  foot = 9,            // foot + 4 side + (x, y, z, yaw)
  foot_velocity = 17,  // foot_velocity + 4 side + (x, y, z, yaw)
  waist_z = 25,
  count = 26
};
}  // namespace field

using StateFields = std::array<double, field::count>;
StateFields to_fields(const State& s);
// Field f of the State is x[f * stride]. Inline (a template only because State, in
// half_step.hpp, needs this header): it runs once per sample.
template <class StateType>
void from_fields(const double* x, std::size_t stride, StateType& s) {
  auto at = [&](int f) { return x[static_cast<std::size_t>(f) * stride]; };
  s.com = {at(field::com_x), at(field::com_y)};
  s.com_velocity = {at(field::com_vx), at(field::com_vy)};
  s.com_acceleration = {at(field::com_ax), at(field::com_ay)};
  s.zmp = {at(field::zmp_x), at(field::zmp_y)};
  s.waist_yaw = at(field::waist_yaw);
  s.waist_z = at(field::waist_z);
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < 4; ++j)
      s.foot[side][j] = at(field::foot + 4 * side + j), s.foot_velocity[side][j] = at(field::foot_velocity + 4 * side + j);
}

struct StateBlock {
  static constexpr int kSize = 64;
  alignas(64) double f[field::count][kSize];
  template <class StateType>
  void get(int i, StateType& s) const {
    from_fields(&f[0][i], kSize, s);
  }
};

}  // namespace footlab::planners::wpg
