#pragma once
// The verdict on a simulated walk (docs/simulation.md): did the robot fall, did a stance foot
// slip, did a centre of pressure stay at a sole's edge, did any body touch anything but a sole
// on the floor; and how far the simulated ZMP and joints were from the planned ones.
#include <string>
#include <vector>

#include "planners/simulation/simulator.hpp"
#include "support/json.hpp"

namespace footlab::planners::simulation {

struct Thresholds {
  double max_tilt_deg = 20;       // fell: the waist's z axis this far from the vertical
  double min_waist_height = 0.4;  // fell: the waist origin below this (m)
  double max_slip = 0.005;        // slipped: a loaded sole's corners moved this far (m, horizontally)
  double max_edge_time = 0.05;    // a loaded foot's CoP at its sole's edge this long (s)
  // Ours: the CoP is "at the edge" within this distance of the sole's outline (m); a foot is
  // loaded (stance) above this normal force (N, 9 % of the robot's weight).
  double edge_band = 0.005;
  double loaded_force = 50;
};

// The angle between the waist's z axis and the vertical (radians).
double waist_tilt(const robot::Pose& waist);
bool has_fallen(const robot::Pose& waist, const Thresholds& th = {});

struct SimulationVerdict {
  bool fell = false;
  double fall_time = 0;           // the first sample that has fallen (when fell)
  bool slipped = false;
  double max_slip = 0;            // m: the largest slide of a loaded sole
  double max_edge_time = 0;       // s: the longest stretch of a loaded CoP at a sole's edge
  int obstacle_contacts = 0;
  double max_zmp_distance = 0;    // m: simulated vs planned ZMP, over the planned samples
  double rms_zmp_distance = 0;
  double max_tracking_error = 0;  // rad: |q - q_ref| over joints and samples
  double min_waist_height = 0, max_tilt_deg = 0;
  std::vector<std::string> reasons;  // empty: the walk passes
  bool passed() const { return reasons.empty(); }
};

SimulationVerdict judge(const robot::Robot& robot, const SimulationTrace& trace, const Thresholds& th = {});
support::Json verdict_json(const SimulationVerdict& v, const Thresholds& th);

}  // namespace footlab::planners::simulation
