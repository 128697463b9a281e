#pragma once
// Random jump instances for tests and benchmarks: the box is cut into square tiles and some
// tiles get one random rectangle or triangle strictly inside, so obstacles are disjoint by
// construction (validation re-checks it). S and G are the box's lower-left and upper-right
// corners, which lie on tile borders and are free.
#include <cstdint>

#include "reductions/jumpgrid_instance.hpp"

namespace footlab::reductions {

struct RandomJumpOptions {
  std::int64_t width = 64, height = 64;  // lattice points of the box [0, width) x [0, height)
  std::int64_t tile = 8;                 // >= 3
  double density = 0.5;                  // probability that a tile holds an obstacle
};

JumpInstance random_jump_instance(const RandomJumpOptions& options, std::uint64_t seed);

}  // namespace footlab::reductions
