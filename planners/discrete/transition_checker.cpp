#include "planners/discrete/transition_checker.hpp"

#include "planners/discrete/step_verifier.hpp"

namespace footlab::planners::discrete {

TransitionChecker::TransitionChecker(const robot::Robot& robot, const scene::Scene& scene,
                                     TransitionModel model, std::shared_ptr<const LowerLegTest> lower_legs,
                                     std::shared_ptr<const UpperBodyBoxes> upper)
    : robot_(robot), scene_(scene), model_(std::move(model)), lower_legs_(std::move(lower_legs)),
      upper_(std::move(upper)) {}

bool TransitionChecker::verified(const scene::Footprint& support, std::size_t transition) {
  if (!verifier_) return true;
  const auto [it, inserted] = verdicts_.try_emplace(ExactEdge::of(support, transition), true);
  if (inserted) {
    ++counts_.exact_checks;
    it->second = verifier_->free(support, transition);
    if (!it->second) ++counts_.exact_rejections;
  }
  return it->second;
}

bool TransitionChecker::free(const scene::Footprint& support, std::size_t transition) {
  ++counts_.checks;
  if (!verdicts_.empty()) {
    const auto it = verdicts_.find(ExactEdge::of(support, transition));
    if (it != verdicts_.end() && !it->second) return false;
  }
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
