#pragma once
// The compliant sole (docs/simulation.md, "The model"): a rubber layer under each foot between the
// sole and the floor (the ankle compliance of HRP-2's feet, which the thesis's checks leave out,
// §3.5.3), massless. The layer is a Winkler foundation: a grid of unilateral spring-dampers across
// the sole's face (trapezoidal weights, so that the grid integrates a uniform layer), each pressing
// on the floor z = 0 where the sole is below it; friction is a stick-slip spring between the sole
// and its anchor on the floor, capped by Coulomb's law. Its forces are explicit: they act on the
// whole robot, whose joints the servos hold, so that 1 kHz is far inside their stability bound.
// Plain C++: dart_world.cpp applies the wrench.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planners/robot/body.hpp"
#include "planners/simulation/model.hpp"

namespace footlab::planners::simulation {

// What the friction spring remembers between steps.
struct SoleContactState {
  bool touching = false;
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  // where the foot frame's origin sticks (world x, y)
  double anchor_yaw = 0;
};

struct SoleForces {
  struct Point {
    Eigen::Vector3d local;  // where the force acts, in the foot frame
    Eigen::Vector3d force;  // world
  };
  std::vector<Point> points;                        // the layer's pressing points, then friction
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // friction's moment about the vertical (world)
  double yaw_limit = 0;  // the largest moment friction gives about the vertical: mu N times the mean lever
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // the floor's total force on the foot (world)
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();     // centre of pressure (world x, y), when force.z() > 0
  int contacts = 0;                                  // pressing points
};

// The grid's points on the sole's face (foot frame) and their weights (summing to 1).
struct SoleGrid {
  std::vector<Eigen::Vector3d> point;
  std::vector<double> weight;
  double polar = 0;  // sum w |(x, y) - the sole's centre|^2: (L^2 + W^2) / 12 for a uniform layer
};
SoleGrid sole_grid(const robot::Box& foot_box, const SoleCompliance& c);

// The layer's stiffness against a tilt of the sole pressed flat (N m/rad): about the foot's x axis
// (roll, k sum w y^2) and y axis (pitch, k sum w x^2), about the sole's centre.
Eigen::Vector2d sole_tilt_stiffness(const robot::Box& foot_box, const SoleCompliance& c);

// The floor's forces on a foot at `foot` (its frame: the sole's face at z = 0 of the frame)
// moving with the linear velocity v of its origin and the angular velocity w (world); the
// friction state is updated.
SoleForces sole_forces(const SoleGrid& grid, const SoleCompliance& c, double friction, const robot::Pose& foot,
                       const Eigen::Vector3d& v, const Eigen::Vector3d& w, SoleContactState& state);

}  // namespace footlab::planners::simulation
