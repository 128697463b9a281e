#include "planners/scene/plan_on_scene.hpp"

#include <cmath>

#include "support/error.hpp"

namespace footlab::planners::scene {

void check_plan_on_scene(const Plan& plan, const Scene& scene, const std::string& where) {
  if (plan.first_support != scene.start.foot) throw InputError(where + ": first_support", "not the scene's start support");
  const Footprint& f = plan.footprints[0];
  if (std::hypot(f.x - scene.start.x, f.y - scene.start.y) > 1e-6 ||
      std::abs(std::remainder(f.theta_deg - scene.start.theta_deg, 360.0)) > 1e-6)
    throw InputError(where + ": footprints[0]", "not the scene's start");
}

}  // namespace footlab::planners::scene
