#pragma once
// The 3D view of a plan's motion for a claim's report (planners/view): one call.
#include <string>
#include <vector>

#include "planners/scene/plan.hpp"
#include "planners/view/walk_view.hpp"
#include "planners/wpg/sequence.hpp"

namespace footlab::planners::discrete {

// <stem>.png (a still at the highest swing) and <stem>.html (the viewer) in ctx.dir, of the walk
// `seq` of `plan` (plan_walk, raw or smoothed: in the frame of the start's support foot) on
// `scene`; returns their names for ClaimResult::artifacts.
std::vector<std::string> plan_view_artifacts(const support::ClaimContext& ctx, const std::string& stem,
                                             const robot::Robot& robot, const scene::Scene& scene,
                                             const scene::Plan& plan, const wpg::Sequence& seq,
                                             const std::string& title);

}  // namespace footlab::planners::discrete
