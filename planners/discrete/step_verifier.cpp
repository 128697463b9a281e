#include "planners/discrete/step_verifier.hpp"

#include "planners/discrete/plan_motion.hpp"
#include "planners/wpg/sequence.hpp"

namespace footlab::planners::discrete {

StepVerifier::StepVerifier(const robot::Robot& robot, const scene::Scene& scene, const TransitionModel& model,
                           double margin)
    : robot_(robot), scene_(scene), model_(model), margin_(margin), grown_(scene::grow_boxes(scene, margin)),
      boxes_(robot, grown_) {}

bool StepVerifier::free(const scene::Footprint& support, std::size_t transition) const {
  const scene::Footprint landing = model_.landing(support, transition);
  if (!scene::sole_free(scene_, robot_, landing) || scene::foot_meets_boxes(scene_, robot_, landing, margin_)) {
    return false;
  }
  const SwingHeights h = model_.swings[transition];
  // The left-support transition, mirrored for a right support (§5.1.1), in radians.
  const wpg::Placement& left = model_.left[transition];
  const double sign = support.foot == robot::Side::left ? 1 : -1;
  const wpg::Placement placement{left.x, sign * left.y, sign * left.yaw};
  const wpg::Sequence walk = wpg::make_walk(robot_, support.foot, {placement}, wpg::BoundarySolve::at_rest,
                                            {h.down > 0 ? h.down : robot_.gait.via_z, h.up > 0 ? h.up : robot_.gait.via_z});
  return walk_free(robot_, grown_, boxes_, walk, support, 0, walk.duration());
}

}  // namespace footlab::planners::discrete
