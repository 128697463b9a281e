#include "planners/continuous/long_steps.hpp"

#include <cmath>
#include <numbers>

#include "planners/continuous/box_sizing.hpp"
#include "planners/wpg/feasibility.hpp"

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

StepFeasibility::StepFeasibility(const robot::Robot& raw, const Validity& construction)
    : raw_(raw),
      construction_(construction),
      self_(std::make_unique<robot::SelfCollision>(raw_)),
      boxes_(std::make_unique<scene::RobotBoxCollision>(raw_, boxes_scene(construction.obstacles()))) {}

StepFeasibility::~StepFeasibility() = default;

bool StepFeasibility::within_reach(const Footprint& support, const FootPose& landing) const {
  const StepReach& reach = construction_.model().beyond_phi_reach;
  const wpg::Placement p = relative_placement(support.pose, landing);
  const double lateral = -robot::lateral_sign(support.foot) * p.y;  // toward the landing foot's side
  return std::abs(p.x) <= reach.x_max && lateral >= reach.lateral_min && lateral <= reach.lateral_max &&
         std::abs(p.yaw) <= reach.yaw_max;
}

bool StepFeasibility::executable(const Footprint& support, const FootPose& landing) const {
  ++evaluations_;
  const Footprint l{robot::other(support.foot), landing, 0};
  // Every tenth sample first (times of the full check's samples, up to rounding): a joint margin or
  // a self-distance there below f_σ's margins (eq. 3.3) makes f_σ negative; a tenth of the cost.
  const wpg::Sequence seq(transition_half_steps(raw_, support, l));
  const wpg::KinematicSummary coarse =
      wpg::kinematic_summary(raw_, *self_, wpg::sample(raw_, seq, 10 * raw_.gait.sample_dt), true);
  const wpg::Margins margins;
  if (!coarse.reachable || coarse.min_joint_margin < margins.jl || coarse.min_self_distance < margins.sc) return false;
  return check_raw_transition(raw_, *self_, construction_.model(), support, l, boxes_.get()).passes();
}

}  // namespace footlab::planners::continuous
