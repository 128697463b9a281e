#include "planners/continuous/long_steps.hpp"

#include <cmath>
#include <numbers>

#include "planners/continuous/box_sizing.hpp"

namespace footlab::planners::continuous {

namespace {
// The scene of the construction checker's boxes (RobotBoxCollision reads a planners/scene Scene).
scene::Scene boxes_scene(const Obstacles& o) {
  scene::Scene s;
  for (const ObstacleBox& b : o.boxes) {
    scene::Box box;
    box.centre = b.centre, box.size = b.size, box.yaw_deg = b.yaw * 180 / std::numbers::pi;
    s.boxes.push_back(box);
  }
  return s;
}
}  // namespace

StepFeasibility::StepFeasibility(const robot::Robot& raw, const Validity& construction, const StepReach& reach)
    : raw_(raw),
      construction_(construction),
      reach_(reach),
      self_(std::make_unique<robot::SelfCollision>(raw_)),
      boxes_(std::make_unique<scene::RobotBoxCollision>(raw_, boxes_scene(construction.obstacles()))) {}

StepFeasibility::~StepFeasibility() = default;

bool StepFeasibility::within_reach(const Footprint& support, const FootPose& landing) const {
  const wpg::Placement p = relative_placement(support.pose, landing);
  const double lateral = -robot::lateral_sign(support.foot) * p.y;  // toward the landing foot's side
  return std::abs(p.x) <= reach_.x_max && lateral >= reach_.lateral_min && lateral <= reach_.lateral_max &&
         std::abs(p.yaw) <= reach_.yaw_max;
}

bool StepFeasibility::executable(const Footprint& support, const FootPose& landing) const {
  ++evaluations_;
  const Footprint l{robot::other(support.foot), landing, 0};
  return check_raw_transition(raw_, *self_, construction_.model(), support, l, boxes_.get()).passes();
}

}  // namespace footlab::planners::continuous
