#pragma once
// A planned motion executed by a simulated robot (DART 6.12; docs/simulation.md): the lower body
// of the robot file as a multibody system whose waist is a free-floating base, on a static floor
// (z <= 0) among the scene's static boxes, with Coulomb friction at every contact and
// position-controlled joints (velocity servos) tracking the planned joint angles at the model's
// control rate. DART stays inside
// dart_world.cpp: this header and the trace it returns are plain C++.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "planners/scene/scene.hpp"
#include "planners/simulation/model.hpp"
#include "planners/simulation/planned_motion.hpp"

namespace footlab::planners::simulation {

struct FootRecord {
  robot::Pose sole;                                  // the simulated foot frame
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // floor's contact force on the foot (world)
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();     // its centre of pressure (world x, y); when force.z() > 0
  int contacts = 0;                                  // contact points with the floor
  // The compliant sole's friction moment about the vertical and the most friction gives (N m; 0
  // with rigid soles): a stance foot twists when the first reaches the second.
  double yaw_moment = 0, yaw_moment_limit = 0;
};

// Bodies of the world: the robot's links (robot::Link), the floor, the scene's boxes.
inline constexpr int kFloor = -1;
inline int box_body(std::size_t box) { return -2 - static_cast<int>(box); }
std::string body_name(int body);  // "right_shin", "floor", "box 0"

struct SimulatedSample {
  double t = 0;                   // the planned sample's time (> the motion's end: held posture)
  robot::Pose waist;
  robot::JointVector q{};         // simulated joint angles
  robot::JointVector q_ref{};     // tracked angles: the planned ones with the stabilizer's correction
  // The stabilizer's correction of each ankle [robot::Side], (pitch, roll) in rad (zero open loop).
  std::array<Eigen::Vector2d, 2> ankle_correction{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<FootRecord, 2> foot;  // [robot::Side]
  std::optional<Eigen::Vector2d> zmp;  // of the floor's contact forces (none without normal force)
  std::optional<Eigen::Vector2d> planned_zmp;  // none in the held posture
  int other_contacts = 0;         // contact points other than a sole on the floor
};

// A contact other than a sole on the floor that begins (it was not there at the previous step).
struct ObstacleContact {
  double t = 0;
  int link = 0, other = kFloor;
};

struct SimulationTrace {
  std::vector<SimulatedSample> samples;   // one per planned sample reached, then the held posture
  std::vector<ObstacleContact> obstacle_contacts;
  double simulated_seconds = 0;           // physics time, settling included
  long steps = 0;
  double total_mass = 0;                  // of the multibody model
};

SimulationTrace simulate(const robot::Robot& robot, const SimulationModel& model, const PlannedMotion& motion,
                         const std::vector<scene::Box>& boxes, const SimulationOptions& options = {});

// The world frames of the model's 7 links (robot::Link order) in a configuration, as DART computes
// them: a check that the multibody model has the kinematics of robot::body_frames.
std::array<robot::Pose, robot::kLinks> model_link_frames(const robot::Robot& robot, const SimulationModel& model,
                                                         const robot::Pose& waist, const robot::JointVector& q);

}  // namespace footlab::planners::simulation
