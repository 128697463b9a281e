#pragma once
// The HRP-2-like lower body read from a YAML file (planners/robot/hrp2.yaml): leg geometry,
// joint limits, point masses, collision shapes, and the gait parameters of the half-step
// walking pattern generator (Ch. 4.2). Every value in the file states whether it is published
// or assumed.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "support/json.hpp"

namespace footlab::planners::robot {

enum class Side { right = 0, left = 1 };
inline Side other(Side s) { return s == Side::left ? Side::right : Side::left; }
inline double lateral_sign(Side s) { return s == Side::left ? 1.0 : -1.0; }
std::string to_string(Side s);

inline constexpr int kLegJoints = 6;   // hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll
inline constexpr int kJoints = 12;     // q0..q5 right leg, q6..q11 left leg
inline int joint_index(Side side, int j) { return (side == Side::left ? kLegJoints : 0) + j; }
extern const std::array<const char*, kLegJoints> kLegJointNames;

struct JointLimits {
  std::array<double, kJoints> lower{}, upper{};  // radians, indexed q0..q11
};

struct PointMass {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // in the link's frame
};

struct Capsule {
  double radius = 0, from = 0, to = 0;  // along -z of the link frame
};
struct Box {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // in the link's frame
};

struct LegGeometry {
  double hip_offset_y = 0, hip_offset_z = 0;
  double thigh_length = 0, shin_length = 0, ankle_height = 0;
  double foot_length = 0, foot_width = 0;
};

struct GaitParameters {
  double waist_height = 0, z_c = 0, g = 0;
  double T = 0, t1 = 0;  // t2 = T - t1
  double via_y = 0, via_z = 0;
  // Least share of a swing during which the foot moves only vertically (optional in the file,
  // default 0): the foot also stays vertical until it is h_clear above the floor.
  double lift_fraction = 0, max_swing_speed = 0, sample_dt = 0;
  double h_clear = 0.05;        // the swing foot moves horizontally only at least this high (m)
  double rise_fraction = 1;     // share of the swing over which the foot rises to via_z (upward)
  double min_shift_gap = 0.3;   // least time between two ZMP shifts under smoothing (s, Fig. 5.7)
  double zmp_margin = 0.01;     // the ZMP stays this far inside the support polygon (m)
  // The via-point heights SF_z(T) a swing may take (§4.2.1: one of the five parameters of a
  // half-step), lowest first; via_z is one of them, the default. Optional in the file (default
  // {via_z}).
  std::vector<double> swing_heights;
  // Long steps: the waist is lowered during a swing so that, where the far leg reaches furthest
  // (the landing foot at touch-down, the rear foot at lift-off, the CoM at rest above the other
  // foot), the knee is bent by at least knee_min_deg; at most by max_waist_drop (§6.7.3: "small
  // variations of the CoM height during the steps"). Optional (default 0: a constant waist).
  double knee_min_deg = 0, max_waist_drop = 0;
  double t2() const { return T - t1; }
  double omega() const;         // sqrt(g / z_c): 1 / the pendulum's time constant
};

struct Robot {
  std::string name;
  LegGeometry legs;
  JointLimits limits;
  PointMass waist_mass, thigh_mass, shin_mass, foot_mass;
  Box waist_box, foot_box;
  Capsule thigh_capsule, shin_capsule;
  GaitParameters gait;
  std::string source;  // the file it was read from

  double total_mass() const {
    return waist_mass.mass + 2 * (thigh_mass.mass + shin_mass.mass + foot_mass.mass);
  }
  support::Json to_json() const;  // a summary recorded in outputs (name, file, gait)
};

// Reads and validates a robot file; InputError naming the file and field.
Robot load_robot(const std::filesystem::path& path);
// planners/robot/hrp2.yaml of the source tree.
std::filesystem::path default_robot_path();
const Robot& default_robot();  // loaded once

}  // namespace footlab::planners::robot
