#pragma once
// The lattice of support-foot states on which searches merge duplicates (§5.3.1): a state is
// the cell of its footprint (cell_xy x cell_xy x cell_theta per support foot) and the via-point
// height of the swing in the air (states with another height have other successors).
#include <cmath>
#include <cstdint>

#include "planners/scene/scene.hpp"

namespace footlab::planners::discrete {

struct LatticeCells {
  double cell_xy = 0.025;       // m: half the model's grid step in x and y (0.05 m)
  double cell_theta_deg = 7.5;  // half the model's grid step in theta (15 degrees)

  // 26 bits per coordinate (+-0.8 km at 2.5 cm), 7 for the angle, 1 for the foot, 4 for the height.
  std::uint64_t key(const scene::Footprint& f, std::size_t height_index) const {
    const auto ix = static_cast<std::int64_t>(std::floor(f.x / cell_xy));
    const auto iy = static_cast<std::int64_t>(std::floor(f.y / cell_xy));
    const auto it = static_cast<std::int64_t>(std::floor((f.theta_deg + 180) / cell_theta_deg));
    return (static_cast<std::uint64_t>(ix & 0x3FFFFFF) << 38) | (static_cast<std::uint64_t>(iy & 0x3FFFFFF) << 12) |
           (static_cast<std::uint64_t>(it & 0x7F) << 5) | (f.foot == robot::Side::left ? 16u : 0u) | (height_index & 0xF);
  }
};

}  // namespace footlab::planners::discrete
