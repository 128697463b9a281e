#pragma once
// The distance field of A* and ARA* (distance_field.hpp) from above: the scene, the cells that
// block a sole centre (dark), the free cells shaded by their shortest path to the goal (light:
// near), contour lines every 0.5 m, and a plan's footprints.
#include <filesystem>

#include "planners/discrete/distance_field.hpp"
#include "planners/scene/plan.hpp"

namespace footlab::planners::discrete {

void render_distance_field(const std::filesystem::path& path, const scene::Scene& scene, const robot::Robot& robot,
                           const DistanceField& field, const scene::Plan* plan = nullptr);

}  // namespace footlab::planners::discrete
