#include "planners/wpg/waist_drop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace footlab::planners::wpg {

double highest_waist(const robot::Robot& robot, double hip_x, double hip_y, double foot_x, double foot_y) {
  const robot::LegGeometry& L = robot.legs;
  const double a = L.thigh_length, b = L.shin_length;
  const double knee = robot.gait.knee_min_deg * std::numbers::pi / 180;
  // Hip to ankle with the knee bent by `knee` (law of cosines; q3 = 0 is the straight leg).
  const double reach2 = a * a + b * b + 2 * a * b * std::cos(knee);
  const double horizontal2 = (foot_x - hip_x) * (foot_x - hip_x) + (foot_y - hip_y) * (foot_y - hip_y);
  if (horizontal2 > reach2) return -std::numeric_limits<double>::infinity();
  // The ankle is ankle_height above the flat sole; the hip hip_offset_z below the waist.
  return L.ankle_height + L.hip_offset_z + std::sqrt(reach2 - horizontal2);
}

double waist_drop(const robot::Robot& robot, const Placement& step) {
  const robot::GaitParameters& G = robot.gait;
  if (G.max_waist_drop <= 0) return 0;
  const double hy = robot.legs.hip_offset_y;
  // Touch-down: the waist above the left foot with its yaw (downward half-step at t1); the right
  // hip at (0, -hy), the right foot at the step.
  const double landing = highest_waist(robot, 0, -hy, step.x, step.y);
  // Lift-off: the waist above the landed right foot with its yaw (upward half-step at t2); the
  // left hip at (0, +hy) in that foot's frame, the left foot where it stands, seen from there.
  const Placement rear = relative(step, {0, 0, 0});
  const double lift_off = highest_waist(robot, 0, hy, rear.x, rear.y);
  const double highest = std::min(landing, lift_off);
  return std::clamp(G.waist_height - highest, 0.0, G.max_waist_drop);
}

}  // namespace footlab::planners::wpg
