#pragma once
// The upper body (above the knees: thighs, waist and the trunk above it) of each transition
// covered by one box, tested against the scene's boxes (Fig. 5.10: "for the upper body simpler
// bounding boxes are used"). The box is axis-aligned in the support foot's frame: the bounding
// box, over every sample of the transition, of the thigh capsules and the waist box, raised up
// to the robot's full height (the trunk, arms and head are not in our lower-body model).
#include <memory>
#include <vector>

#include "planners/discrete/transition_model.hpp"
#include "planners/robot/robot_model.hpp"
#include "planners/scene/box_collision.hpp"
#include "planners/wpg/half_step.hpp"

namespace footlab::planners::discrete {

inline constexpr double kHrp2Height = 1.539;  // m, HRP-2's height (published, Kaneko et al. 2004)

class UpperBodyBoxes {
 public:
  // One box per transition of `model` (sampled every `dt`; <= 0: the gait's sample_dt).
  UpperBodyBoxes(const robot::Robot& robot, const scene::Scene& scene, const TransitionModel& model,
                 double height = kHrp2Height, double dt = 0, int jobs = 1);
  // The boxes of `transitions` against another scene (nothing shared with it: FCL objects are
  // made anew, so that the two can be used on different threads).
  UpperBodyBoxes(const UpperBodyBoxes& transitions, const scene::Scene& scene);
  ~UpperBodyBoxes();
  // Does the box of transition `transition` from `support` meet a box of the scene?
  bool collides(const scene::Footprint& support, std::size_t transition) const;
  // The box in the left support foot's frame: lower and upper corners.
  const std::array<Eigen::Vector3d, 2>& bounds(std::size_t transition) const { return bounds_[transition]; }

 private:
  void make_shapes();
  std::vector<std::array<Eigen::Vector3d, 2>> bounds_;
  std::vector<std::shared_ptr<fcl::Boxd>> shapes_;
  scene::BoxObstacles boxes_;
};

}  // namespace footlab::planners::discrete
