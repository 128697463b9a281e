#include "planners/continuous/room_goals.hpp"

#include <cmath>

#include "support/error.hpp"
#include "support/rng.hpp"

#ifndef FOOTLAB_EXAMPLES_DIR
#error "FOOTLAB_EXAMPLES_DIR must be defined by planners/continuous/CMakeLists.txt"
#endif

namespace footlab::planners::continuous {

std::filesystem::path examples_dir() { return FOOTLAB_EXAMPLES_DIR; }

std::vector<RoomGoal> random_goals(const Checkers& c, const scene::Scene& scene, std::size_t count, std::uint64_t seed,
                                   double radius) {
  support::Rng rng(support::derive_seed(seed, 0x9041));
  std::vector<RoomGoal> goals;
  Footprint start = start_of(scene);
  std::optional<PhiConfig> start_cfg = start_config(c.planning, start.pose, start.foot);
  ensure(start_cfg.has_value(), "random_goals: the scene's start holds no valid configuration of Φ");
  for (int attempt = 0; goals.size() < count; ++attempt) {
    ensure(attempt < 100000, "random_goals: no goal found");
    const GoalDisk g{{rng.uniform(scene.bounds.xmin + 0.3, scene.bounds.xmax - 0.3), rng.uniform(scene.bounds.ymin + 0.3, scene.bounds.ymax - 0.3)},
                     radius};
    if (distance(g.centre, start.pose.p) < 1.2) continue;
    const double theta0 = rng.uniform(-M_PI, M_PI);
    for (int k = 0; k < 12; ++k) {
      const Part part = k % 2 == 0 ? Part::left : Part::right;
      const PhiConfig cfg = goal_config(c.planning.model(), g, part, theta0 + M_PI * (k / 2) / 3);
      if (!c.planning.valid(cfg)) continue;
      const auto foot = goal_foot(c.planning, cfg, g);
      if (!foot) continue;
      const Footprint next{foot->part == Part::left ? robot::Side::left : robot::Side::right, foot->pose, 0};
      const auto next_cfg = start_config(c.planning, next.pose, next.foot);
      if (!next_cfg) continue;
      goals.push_back({start, *start_cfg, g});
      start = next, start_cfg = next_cfg;
      break;
    }
  }
  return goals;
}

}  // namespace footlab::planners::continuous
