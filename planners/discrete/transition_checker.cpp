#include "planners/discrete/transition_checker.hpp"

namespace footlab::planners::discrete {

TransitionChecker::TransitionChecker(const robot::Robot& robot, const scene::Scene& scene,
                                     TransitionModel model, std::shared_ptr<const LowerLegTest> lower_legs,
                                     std::shared_ptr<const UpperBodyBoxes> upper)
    : robot_(robot), scene_(scene), model_(std::move(model)), lower_legs_(std::move(lower_legs)),
      upper_(std::move(upper)) {}

bool TransitionChecker::free(const scene::Footprint& support, std::size_t transition) {
  ++counts_.checks;
  if (!scene::sole_free(scene_, robot_, model_.landing(support, transition))) {
    ++counts_.sole_rejections;
    return false;
  }
  if (upper_ && upper_->collides(support, transition)) {
    ++counts_.upper_body_rejections;
    return false;
  }
  if (!lower_legs_->free(support, transition)) {
    ++counts_.lower_leg_rejections;
    return false;
  }
  return true;
}

}  // namespace footlab::planners::discrete
