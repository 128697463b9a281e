#pragma once
// The continuous planner's model (§6.7): Φ's parameters (r, h, the range of δ of Fig. 6.11, the
// yaw tolerance of the feet), the two-level hybrid bounding box (two lower boxes below h_m,
// one upper box above), the ∩-shaped raw-step gait and the two collision margins (§6.7.2).
// Read from the "continuous" section of the robot file (planners/robot/hrp2.yaml), where the
// box sizes are recorded as measured by measure_boxes (box_sizing.hpp).
#include <filesystem>
#include <string>

#include "geometry/phi.hpp"
#include "planners/robot/robot_model.hpp"

namespace footlab::planners::continuous {

// Φ of Fig. 6.5 with the homothety δ ∈ [-delta_max, delta_max] (Fig. 6.11). A foot placed in
// Φ_L or Φ_R has the orientation of Φ up to yaw_tolerance (rad).
struct PhiShape {
  double r = 0, h = 0, delta_max = 0, yaw_tolerance = 0;
  geometry::PhiParams params() const;  // r and h as exact rationals of the doubles
};
// geometry::part_depth without the rationals: the distance of p to the complement of the part
// (negative outside), for Φ_L(δ) / Φ_R(δ) of the configuration.
double part_depth(const PhiShape& phi, const geometry::PhiConfig& config, geometry::Part part, geometry::Vec2 p);

// A lower box: the footprint rectangle (in the foot's frame, x forward) extruded from the
// floor to h_m. It holds everything of its leg below h_m while that foot is on, leaves or
// lands on its placement during a raw step.
struct LowerBox {
  double length = 0, width = 0, centre_x = 0;
};
// The upper box: a rectangle in Φ's frame (centred between E_L and E_R, Φ's orientation, §6.7.1)
// extruded from h_m to `top`; it holds everything above h_m around a double support in Φ.
struct UpperBox {
  double length = 0, width = 0, centre_x = 0, top = 0;
};

// The ∩-shaped raw steps (§6.7.1, Fig. 6.14): the half-step generator with the swing foot raised
// to via_z at the via-point posture, moving horizontally only once its sole is at least
// h_m + clearance above the floor; its own half-step duration T and t1, as such steps are slow
// (§6.7.3) — the swing travels far — and the smoothing of phase 3 speeds them up.
struct RawStepGait {
  double via_z = 0, clearance = 0, T = 0, t1 = 0;
};

// The box of relative placements (the landing foot in the support foot's frame, lateral offset
// toward the landing foot's side, yaw) outside which phase 2 evaluates no step beyond Φ
// (long_steps.hpp): a cheap filter around the raw gait's measured reach.
struct StepReach {
  double x_max = 0, lateral_min = 0, lateral_max = 0, yaw_max = 0;
};

struct ContinuousModel {
  double h_m = 0;
  PhiShape phi;
  LowerBox lower;
  UpperBox upper;
  RawStepGait raw;
  StepReach beyond_phi_reach;
  double planning_margin = 0, construction_margin = 0;  // §6.7.2: planning > construction
  double upper_body_length = 0, upper_body_width = 0;   // the body above the waist (envelope)
  std::string source;
};

// Reads the "continuous" section of a robot file; InputError naming the file and field.
ContinuousModel load_continuous_model(const std::filesystem::path& robot_file);
const ContinuousModel& default_continuous_model();  // of robot::default_robot_path(), loaded once

// The robot whose half-steps are the ∩-shaped raw steps: via_z raised and h_clear = h_m +
// clearance, so that the swing sole is that high when it starts to move horizontally.
robot::Robot raw_step_robot(const robot::Robot& robot, const ContinuousModel& model);
// The share L of the swing foot's rise with via_z · B(L) = h_m + clearance (B:
// wpg::smooth_profile): the foot moves horizontally from L · rise_fraction of the swing on.
double raw_lift_fraction(const ContinuousModel& model);

}  // namespace footlab::planners::continuous
