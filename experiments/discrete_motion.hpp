#pragma once
// The motion of a discrete plan, as `footlab plan discrete --traj` makes it and the Python module
// returns it (python/planners.cpp): the plan's half-steps (§4.2.1), raw or smoothed (§5.3.2), or
// the whole walk by the preview-control execution generator (planners/preview/execution.hpp),
// checked body by body against the scene before it is kept; and the CLI's summary line.
#include <string>
#include <vector>

#include "planners/scene/plan.hpp"
#include "planners/scene/scene.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/json.hpp"

namespace footlab::experiments {

struct DiscreteMotionOptions {
  std::string generator = "halfstep";  // halfstep or preview (--generator)
  bool smooth = false;                 // halfstep only (--smooth)
  double smooth_budget = 60;           // s (--smooth-budget)
  bool dynamic_filter = false;         // halfstep only (--dynamic-filter): wpg/dynamic_filter.hpp
};
// InputError naming the CLI's flag when the options do not go together.
void check_discrete_motion_options(const DiscreteMotionOptions& options);

struct DiscreteMotion {
  // False: the preview motion meets the scene, and is not kept (samples and doc empty).
  bool clear = true;
  std::vector<planners::wpg::Sample> samples;  // in the frame of the start's support foot
  support::Json doc;                           // the generator's TRAJ.json (discrete::write_motion completes it)
  std::string summary;                         // the CLI's line about the motion
};
// The motion of a found plan.
DiscreteMotion discrete_motion(const planners::robot::Robot& robot, const planners::scene::Scene& scene,
                               const planners::scene::Plan& plan, const DiscreteMotionOptions& options);

}  // namespace footlab::experiments
