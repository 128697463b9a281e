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

// The rubber layer under each sole (planners/simulation/compliant_sole.hpp): its normal stiffness
// and damping for the whole sole, spread over a grid_x x grid_y grid of points across the sole's
// face (edges included), and the tangential stiffness and damping of its friction spring.
struct SoleCompliance {
  double thickness = 0;             // m: the layer, the bottom of the foot's box; it bottoms out there
  double stiffness = 0;             // N/m
  double damping = 0;               // N s/m
  double tangential_stiffness = 0;  // N/m
  double tangential_damping = 0;    // N s/m
  int grid_x = 0, grid_y = 0;       // points along the sole's length and width
};

// The stabilizer's gains (stabilizer.hpp, the robot file's simulation.stabilizer; assumed): the
// ankle's damping against the floor's moment on the foot in pitch and roll, the time constant of
// the relaxation back to the planned angles, the load below which the damping stops decreasing
// with the load (stabilizer.hpp), and the margin inside the sole's outline that bounds a desired
// centre of pressure.
// The ZMP the feet's desired CoPs share: TRAJ.csv's planned ZMP (the pendulum's), or the
// multibody ZMP of the planned motion (its point masses, by finite differences of the samples).
enum class DesiredZmp { planned, multibody };
struct StabilizerGains {
  DesiredZmp desired_zmp = DesiredZmp::multibody;
  double pitch_damping = 0;  // N m s/rad
  double roll_damping = 0;   // N m s/rad
  double relax_time = 0;     // s
  double light_load = 0;     // N
  double cop_margin = 0;     // m
};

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
  SoleCompliance sole;
  StabilizerGains stabilizer;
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
  // Rigid soles: the feet's whole boxes on the floor through DART's contacts, without the rubber
  // layer (the model before the compliant soles, kept for comparison: docs/simulation.md).
  bool rigid_soles = false;
  // Open loop: the planned joint angles alone, without the stabilizer (stabilizer.hpp).
  bool open_loop = false;
};

}  // namespace footlab::planners::simulation
