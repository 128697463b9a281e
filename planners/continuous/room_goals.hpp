#pragma once
// The experiment of §6.8 on the reconstructed room (examples/room.json): 8 consecutive random
// goals, the same for every planner. Goal i starts where goal i - 1 ends: a support foot in the
// goal disk of goal i - 1 (the first starts at the scene's start).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "planners/continuous/pipeline.hpp"

namespace footlab::planners::continuous {

std::filesystem::path examples_dir();  // the source tree's examples/

struct RoomGoal {
  Footprint start;
  PhiConfig start_config;
  GoalDisk goal;
};
// Goals uniform in the floor shrunk by 0.3 m, at least 1.2 m from their start, kept when a
// configuration of Φ satisfies the goal and the foot found there can start the next goal.
std::vector<RoomGoal> random_goals(const Checkers& checkers, const scene::Scene& scene, std::size_t count,
                                   std::uint64_t seed, double radius = 0.15);

}  // namespace footlab::planners::continuous
