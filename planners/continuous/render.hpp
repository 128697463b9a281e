#pragma once
// PLAN.svg of the continuous planner: the scene (planners/scene's drawing), the upper box at the
// path's vertices (light), Φ's centre along the path (thin), and the footprints as sole outlines,
// left and right in two colours, numbered every k-th, with a magnified window around the middle
// footprint.
#include <filesystem>

#include "planners/continuous/pipeline.hpp"

namespace footlab::planners::continuous {

void render_plan(const std::filesystem::path& path, const scene::Scene& scene, const robot::Robot& robot,
                 const ContinuousModel& model, const ContinuousResult& result);

// The hybrid bounding box (docs/continuous.md): from above, Φ(0, 0, 0, δ) with its parts, the
// upper box, and the lower boxes of a pair of feet in the parts; beside it, seen from the side,
// the lower boxes up to h_m and the upper box from h_m to its top, with the robot's legs in one
// posture of a raw step (the swing foot at h_m, about to travel).
void render_model(const std::filesystem::path& path, const robot::Robot& robot, const ContinuousModel& model, double delta);

}  // namespace footlab::planners::continuous
