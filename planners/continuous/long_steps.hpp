#pragma once
// Steps beyond Φ (phase 2). Algorithm 4 places the moving foot so that both feet lie in the parts of
// one configuration of Φ, whose stepping capability (§6.2) is a conservative model of the robot's.
// A landing pose that Φ does not pair with the support foot may still be a step the robot can
// execute: its raw ∩-shaped transition (the one phase 3 builds) has f_σ >= 0 (eq. 3.3), every leg
// point below h_m stays inside the lower boxes of the two placements (so that the lower boxes,
// free, keep the motion below h_m free, §6.7.1), and no body of the robot meets a box of the scene
// (FCL, the real bodies: the upper box was sized around Φ's pairs, not around such steps).
#include <atomic>
#include <memory>

#include "planners/continuous/motion.hpp"

namespace footlab::planners::continuous {

class StepFeasibility {
 public:
  // `raw`: the raw-step robot (raw_step_robot); the scene's boxes are those of `construction`, the
  // reach box its model's beyond_phi_reach.
  StepFeasibility(const robot::Robot& raw, const Validity& construction);
  ~StepFeasibility();

  // The cheap filter: the placement lies in the model's reach box.
  bool within_reach(const Footprint& support, const FootPose& landing) const;
  // The transition (support, landing) of the raw walk passes the three tests above.
  bool executable(const Footprint& support, const FootPose& landing) const;
  std::size_t evaluations() const { return evaluations_.load(); }
  const robot::Robot& robot() const { return raw_; }

 private:
  robot::Robot raw_;
  const Validity& construction_;
  std::unique_ptr<robot::SelfCollision> self_;
  std::unique_ptr<scene::RobotBoxCollision> boxes_;
  mutable std::atomic<std::size_t> evaluations_{0};
};

}  // namespace footlab::planners::continuous
