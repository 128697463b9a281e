#include "planners/discrete/plan_view.hpp"

#include "planners/wpg/sampling.hpp"

namespace footlab::planners::discrete {

std::vector<std::string> plan_view_artifacts(const support::ClaimContext& ctx, const std::string& stem,
                                             const robot::Robot& robot, const scene::Scene& scene,
                                             const scene::Plan& plan, const wpg::Sequence& seq,
                                             const std::string& title) {
  const view::Motion motion = view::motion_of(robot, wpg::sample(robot, seq, robot.gait.sample_dt), plan.footprints[0]);
  view::WalkView v;
  v.scene = &scene;
  v.footprints = plan.footprints;
  v.title = title;
  return view::walk_view_artifacts(ctx, stem, robot, motion, v);
}

}  // namespace footlab::planners::discrete
