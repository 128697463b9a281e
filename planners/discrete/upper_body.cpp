#include "planners/discrete/upper_body.hpp"

#include <numbers>

#include "planners/robot/link_geometry.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/parallel.hpp"

namespace footlab::planners::discrete {

namespace {

void grow(std::array<Eigen::Vector3d, 2>& b, const Eigen::Vector3d& p) {
  b[0] = b[0].cwiseMin(p);
  b[1] = b[1].cwiseMax(p);
}

std::array<Eigen::Vector3d, 2> upper_body_bounds(const robot::Robot& robot, const wpg::Placement& step,
                                                 SwingHeights swing, double dt, double height) {
  const double inf = std::numeric_limits<double>::infinity();
  std::array<Eigen::Vector3d, 2> b{Eigen::Vector3d::Constant(inf), Eigen::Vector3d::Constant(-inf)};
  const wpg::Sequence walk = wpg::make_walk(robot, robot::Side::left, {step}, wpg::BoundarySolve::at_rest,
                                            {swing.down, swing.up});
  const robot::Pose waist_offset = robot::link_geometry_offset(robot, robot::waist);
  const Eigen::Vector3d half = robot.waist_box.size / 2;
  const robot::Capsule& thigh = robot.thigh_capsule;
  for (const wpg::Sample& s : wpg::sample(robot, walk, dt)) {
    const robot::BodyFrames f = robot::body_frames(robot, wpg::waist_pose(robot, s.state), s.q);
    const robot::Pose w = f.link[robot::waist] * waist_offset;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d c{corner & 1 ? half.x() : -half.x(), corner & 2 ? half.y() : -half.y(),
                              corner & 4 ? half.z() : -half.z()};
      grow(b, w.apply(c));
    }
    for (int link : {robot::left_thigh, robot::right_thigh})
      for (double along : {thigh.from, thigh.to}) {
        const Eigen::Vector3d p = f.link[link].apply({0, 0, -along});
        grow(b, p - Eigen::Vector3d::Constant(thigh.radius));
        grow(b, p + Eigen::Vector3d::Constant(thigh.radius));
      }
  }
  b[1].z() = std::max(b[1].z(), height);
  return b;
}

}  // namespace

UpperBodyBoxes::UpperBodyBoxes(const robot::Robot& robot, const scene::Scene& scene, const TransitionModel& model,
                               double height, double dt, int jobs)
    : bounds_(model.size()), boxes_(scene) {
  if (dt <= 0) dt = robot.gait.sample_dt;
  support::parallel_for(model.size(), jobs, [&](std::size_t i) {
    bounds_[i] = upper_body_bounds(robot, model.left[i], model.swings[i], dt, height);
  });
  make_shapes();
}

UpperBodyBoxes::UpperBodyBoxes(const UpperBodyBoxes& transitions, const scene::Scene& scene)
    : bounds_(transitions.bounds_), boxes_(scene) {
  make_shapes();
}

void UpperBodyBoxes::make_shapes() {
  for (const auto& b : bounds_) {
    const Eigen::Vector3d size = b[1] - b[0];
    shapes_.push_back(std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()));
    shapes_.back()->computeLocalAABB();  // the bounding sphere of BoxObstacles::collides
  }
}

UpperBodyBoxes::~UpperBodyBoxes() = default;

bool UpperBodyBoxes::collides(const scene::Footprint& support, std::size_t transition) const {
  if (boxes_.size() == 0) return false;
  Eigen::Vector3d centre = (bounds_[transition][0] + bounds_[transition][1]) / 2;
  if (support.foot == robot::Side::right) centre.y() = -centre.y();  // the mirror image y -> -y
  const robot::Pose foot = robot::yaw_pose(support.x, support.y, 0, support.theta_deg * std::numbers::pi / 180);
  const robot::Pose box{foot.R, foot.apply(centre)};
  return boxes_.collides(*shapes_[transition], scene::to_fcl(box));
}

}  // namespace footlab::planners::discrete
