#pragma once
// The 25 numbers of a State (half_step.hpp) as fields, for evaluating the time functions of
// many samples at once, field by field (structure of arrays): a block of a few samples
// (StateBlock, for one half-step's terms) and columns over all samples (StateColumns, for a
// sequence). Writing fields into a State and reading them back gives the same bits.
#include <array>
#include <cstddef>
#include <vector>

namespace footlab::planners::wpg {

struct State;

namespace field {
enum : int {
  com_x, com_y, com_vx, com_vy, com_ax, com_ay, zmp_x, zmp_y, waist_yaw,
  foot = 9,            // foot + 4 side + (x, y, z, yaw)
  foot_velocity = 17,  // foot_velocity + 4 side + (x, y, z, yaw)
  count = 25
};
}  // namespace field

using StateFields = std::array<double, field::count>;
StateFields to_fields(const State& s);
// Field f of the State is x[f * stride].
void from_fields(const double* x, std::size_t stride, State& s);

struct StateBlock {
  static constexpr int kSize = 64;
  alignas(64) double f[field::count][kSize];
};

struct StateColumns {
  std::size_t n = 0;
  std::vector<double> data;  // field f of sample i at data[f * n + i]
  void resize(std::size_t samples) { n = samples, data.resize(field::count * n); }
  double* operator[](int f) { return data.data() + static_cast<std::size_t>(f) * n; }
  const double* operator[](int f) const { return data.data() + static_cast<std::size_t>(f) * n; }
  void get(std::size_t i, State& s) const { from_fields(data.data() + i, n, s); }
};

}  // namespace footlab::planners::wpg
