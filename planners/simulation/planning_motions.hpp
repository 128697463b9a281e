#pragma once
// The motions of the planning claims (ch5-smoothing, ch5-stepping-over, ch6-online), built by the
// claims' own code (discrete/claim_motions.hpp, continuous/online_claim_runs.hpp) with the same
// seeds, in their scenes' frames and with their scenes' boxes, for walk-in-simulation: the
// smoothed motion of each found plan, the online motion of each goal.
#include <memory>
#include <string>
#include <vector>

#include "planners/scene/scene.hpp"
#include "planners/simulation/planned_motion.hpp"
#include "support/claim.hpp"

namespace footlab::planners::simulation {

struct ScenarioMotion {
  std::string claim;  // "ch5-smoothing", "ch5-stepping-over", "ch6-online"
  std::string label;  // the scene and the run
  std::shared_ptr<const robot::Robot> robot;  // whose gait made it (ch6-online: the raw-step robot)
  PlannedMotion motion;
  std::vector<scene::Box> boxes;
};

// At quick scale (make run, make test keep short) the first plan on Setup 2 (ch5-smoothing) and
// the online claim's second goal; at full scale ch5-smoothing's plans on both setups, the first
// two plans on each stepping-over scene and the online claim's goals. Plans not found give no
// motion.
std::vector<ScenarioMotion> planning_claim_motions(const support::ClaimContext& ctx);

}  // namespace footlab::planners::simulation
