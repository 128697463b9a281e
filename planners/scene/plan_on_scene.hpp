#pragma once
// A plan read beside a scene must start where the scene does.
#include <string>

#include "planners/scene/plan.hpp"

namespace footlab::planners::scene {

// InputError naming `where` (the plan file) unless the plan's first support is the scene's start
// support and its footprints[0] the scene's start (within 1e-6 m and 1e-6 degree: decimals).
void check_plan_on_scene(const Plan& plan, const Scene& scene, const std::string& where);

}  // namespace footlab::planners::scene
