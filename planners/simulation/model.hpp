#pragma once
// What the rigid-body model of the lower body needs beyond the robot file's links, masses and
// centres of mass: inertias, the link between the hip yaw and hip roll joints, joint torque
// limits, the joint servos' bandwidth and rate (the "simulation" section of the robot file,
// planners/robot/hrp2.yaml; every value assumed), and the options of one run.
#include <array>
#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "planners/robot/body.hpp"
#include "support/json.hpp"

namespace footlab::planners::simulation {

using LegArray = std::array<double, robot::kLegJoints>;  // per joint of one leg, the robot file's order

struct SimulationModel {
  std::array<Eigen::Vector3d, robot::kLinks> inertia;  // principal moments about the link's CoM (link axes)
  double hip_link_mass = 0;
  Eigen::Vector3d hip_link_inertia = Eigen::Vector3d::Zero();
  LegArray torque_limit{};
  // Each joint is a velocity servo (solved with the contacts, within its torque limit) commanded
  // dq_ref + servo_bandwidth (q_ref - q): its position error decays at this rate (1/s).
  double servo_bandwidth = 0;
  double control_rate = 1000;  // Hz: the servos' commands and the physics step
  double settle_time = 0;      // s: first posture held before t = 0
  double hold_time = 0;        // s: last posture held after the motion
  std::string source;
  double control_dt() const { return 1 / control_rate; }
  support::Json to_json() const;  // recorded in SIM.json
};

// The "simulation" section of the robot file; InputError naming the file and field.
SimulationModel load_simulation_model(const std::filesystem::path& robot_file);

// DART's FCLCollisionDetector with FCL's primitive shapes; the same with every shape as a mesh
// (DART's default world); DART's own DARTCollisionDetector (boxes and spheres only).
enum class Detector { fcl, fcl_mesh, dart };
std::string to_string(Detector d);
Detector parse_detector(const std::string& text, const std::string& where);

struct SimulationOptions {
  double friction = 0.7;  // Coulomb coefficient of every contact
  Detector detector = Detector::fcl;
  // Stop once the robot has fallen (the rest of the motion cannot change the verdict).
  bool stop_at_fall = true;
};

}  // namespace footlab::planners::simulation
