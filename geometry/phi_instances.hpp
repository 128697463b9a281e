#pragma once
// Random instances of the two directions of Thm 6.2.1 / 6.5.1 (claim thm-6.2.1, `footlab phi
// random`): model r = 1, h = 3/10, d_F = 1/5, relative orientation at most arccos(4/5).
#include <cstdint>
#include <optional>

#include "geometry/environment.hpp"
#include "geometry/phi.hpp"

namespace footlab::geometry {

SteppingModel claim_model(bool interior);

// (a): a random feasible walk of 6–12 steps and obstacles scattered between its feet.
struct StepsInstance {
  Environment env;
  StepPlan plan;
};
StepsInstance random_steps_instance(bool interior, std::uint64_t seed);

// (b): start and goal stances, obstacles, and a certified Φ path from the simple planner
// (straight line in R² × SO(2) × (-1, 1), else through one random waypoint, 8 tries). Empty
// `path` when the planner finds none.
struct PathInstance {
  Environment env;
  Stance start, goal;
  std::optional<PhiPath> path;
};
std::optional<PathInstance> random_path_instance(bool interior, std::uint64_t seed);

}  // namespace footlab::geometry
