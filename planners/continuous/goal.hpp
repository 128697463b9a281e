#pragma once
// The planning problem's two ends for Φ: the start configuration that holds the support foot of
// ENV.json's start, and the goal region — the configurations whose Φ_L or Φ_R holds a free
// lower-box pose with the foot's centre within the goal's radius (ENV.json: "a plan reaches
// the goal when a support foot's centre lands within the radius").
#include <optional>

#include "planners/continuous/validity.hpp"
#include "planners/robot/robot_model.hpp"

namespace footlab::planners::continuous {

struct GoalDisk {
  Vec2 centre;
  double radius = 0;
};

// Φ with the support foot at its part's deepest point, Φ's orientation the foot's, δ = 0; the
// first of a few such configurations (the foot at other candidate points of its part) that is
// valid; nullopt if none is.
std::optional<PhiConfig> start_config(const Validity& validity, const FootPose& support, robot::Side side);

struct GoalFoot {
  Part part;
  FootPose pose;
};
// A free pose of Φ_L or Φ_R of the configuration with its centre in the goal disk: the goal's
// centre with Φ's orientation, then Halton points of the disk.
std::optional<GoalFoot> goal_foot(const Validity& validity, const PhiConfig& config, const GoalDisk& goal);

// A configuration that puts the goal's centre at the deepest point of `part` with orientation
// theta (δ = 0): what the goal sampler proposes.
PhiConfig goal_config(const ContinuousModel& model, const GoalDisk& goal, Part part, double theta);

}  // namespace footlab::planners::continuous
