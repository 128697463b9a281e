#pragma once
// The exact check of one transition from one support foot, run on every step of a plan before
// the plan is returned (the lazy validation of OMPL's lazy planners: the swept volumes of
// §5.1.2 stay the fast filter, this decides). Independent of the swept volumes:
//  - the landing foot's box seen from above, grown by the margin, against the outlines of the
//    boxes it could touch, and the sole against the holes and the floor's bounds (exact
//    predicates, planners/scene/sole.cpp);
//  - the real bodies of the legs (the FCL shapes of the robot file) at every sample of the
//    transition's raw motion (wpg::make_walk, sampled every gait.sample_dt) against the boxes
//    grown by the margin on every side, and the feet on the floor against the holes and the
//    bounds (walk_free, the classical checks of §5.3.2).
// A body moves at most about 1 cm between two samples 5 ms apart (the swing-speed bound of
// 2 m/s), so a body that touches a box between two samples is within half that of the box at
// the nearest sample, inside the 1 cm margin.
#include "planners/discrete/swept_direct.hpp"
#include "planners/discrete/transition_model.hpp"
#include "planners/scene/box_collision.hpp"
#include "planners/scene/scene.hpp"

namespace footlab::planners::discrete {

class StepVerifier {
 public:
  StepVerifier(const robot::Robot& robot, const scene::Scene& scene, const TransitionModel& model,
               double margin = kThesisMargin);
  // Is transition `transition` from `support` free by both tests? Thread-safe.
  bool free(const scene::Footprint& support, std::size_t transition) const;
  double margin() const { return margin_; }

 private:
  const robot::Robot& robot_;
  const scene::Scene& scene_;
  TransitionModel model_;  // a copy: the verifier may outlive the model it was made from
  double margin_;
  scene::Scene grown_;  // the scene with every box grown by the margin on every side
  scene::RobotBoxCollision boxes_;
};

}  // namespace footlab::planners::discrete
