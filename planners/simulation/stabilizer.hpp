#pragma once
// The simulated robot's stabilizer (docs/simulation.md, "The stabilizer"): ankle damping control,
// the foot torque control of HRP-2's stabilizer (Kajita et al. 2010, "Biped walking stabilization
// based on linear inverted pendulum tracking", §III-C). Each foot's ankle pitch and roll references
// are corrected by a first-order law driven by the error between the moment of the floor's
// pressure on that foot about its desired centre of pressure and zero:
//   d(dq)/dt = tau / D(f_z) - dq / T_relax,   tau = R_foot^T ((cop - cop_desired) x (0, 0, f_z)),
// the foot yields to the moment like a damper in series with the sole, and the correction relaxes
// back to the planned angles with the time constant T_relax. The damping D(f_z) is D with the
// robot's weight W on the foot and D f_z / W below, down to light_load (ours: a lightly loaded
// foot's moment is bounded by its load, and with a fixed D it would flatten too slowly). The
// desired CoPs are the desired ZMP (stabilizer_reference) distributed to the feet the plan has on
// the floor (desired_cops). Plain C++: dart_world.cpp measures the feet and applies the
// corrections to the servos' references.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "planners/robot/body.hpp"
#include "planners/simulation/model.hpp"
#include "planners/simulation/planned_motion.hpp"

namespace footlab::planners::simulation {

// What the stabilizer tracks, per sample of the motion: the ZMP the desired CoPs share (TRAJ.csv's,
// or the multibody ZMP of the planned motion: wpg::multibody_zmp of its point masses, what the
// simulated robot's contact forces would give if it tracked the motion exactly with its feet
// flat), and which feet [robot::Side] the plan has on the floor (the sole within
// kPlannedSupportHeight of z = 0).
inline constexpr double kPlannedSupportHeight = 0.001;  // m
struct StabilizerReference {
  std::vector<Eigen::Vector2d> zmp;
  std::vector<std::array<bool, 2>> support;
};
StabilizerReference stabilizer_reference(const robot::Robot& robot, const PlannedMotion& motion, DesiredZmp which);

// What the stabilizer reads of one foot: the floor's normal force on it, its centre of pressure
// (world x, y; meaningful when normal > 0) and the foot frame (the sole's face at z = 0 of it).
struct FootMeasurement {
  double normal = 0;
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  robot::Pose sole;
};

// The desired centre of pressure of each foot [robot::Side] at `sole` for the ZMP p, shared by the
// feet the plan has on the floor (`support`) as Kajita et al. 2010 distribute the ZMP (§III-B):
// p's nearest point s on the segment between the supporting soles' centres splits the load, and
// each supporting foot's desired CoP is its sole's centre moved by p - s (statics then share the
// weight by the lever); with one foot on the floor, p itself. Each is clamped into its sole's
// outline less `margin`. A foot in the air has its sole's centre (it carries no moment). The plan's
// contacts, not the measured loads, decide: on stiff soles a double support's load share follows
// micrometres of the feet's heights, and a share read from the loads would hold whichever it finds.
std::array<Eigen::Vector2d, 2> desired_cops(const robot::Robot& robot, double margin,
                                            const std::array<robot::Pose, 2>& sole, const std::array<bool, 2>& support,
                                            const Eigen::Vector2d& zmp);

class AnkleStabilizer {
 public:
  AnkleStabilizer(const robot::Robot& robot, const StabilizerGains& gains) : robot_(robot), gains_(gains) {}

  // One control step of dt: the feet as measured, the desired ZMP and the plan's supporting feet at
  // this time. Integrates the damping law (exactly over dt for a constant moment) and keeps the
  // corrections' rates.
  void step(const std::array<FootMeasurement, 2>& feet, const Eigen::Vector2d& zmp, const std::array<bool, 2>& support,
            double dt);

  // The corrections added to the references: each ankle's pitch (joint 4) and roll (joint 5).
  void correct(robot::JointVector& q_ref, robot::JointVector& dq_ref) const;

  // Per foot [robot::Side]: (pitch, roll) correction (rad) and its rate (rad/s).
  const std::array<Eigen::Vector2d, 2>& correction() const { return dq_; }
  const std::array<Eigen::Vector2d, 2>& rate() const { return rate_; }

 private:
  const robot::Robot& robot_;
  StabilizerGains gains_;
  std::array<Eigen::Vector2d, 2> dq_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<Eigen::Vector2d, 2> rate_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

}  // namespace footlab::planners::simulation
