#pragma once
// The motion a simulated robot tracks: per sample the waist pose, the 12 joint angles and the
// planned ZMP, read from TRAJ.csv (the columns of `footlab wpg sequence`, docs/formats-wpg.md) in
// the scene's frame, the floor at z = 0.
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "planners/robot/body.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::simulation {

struct PlannedSample {
  double t = 0;
  robot::Pose waist;
  robot::JointVector q{};
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
};

struct PlannedMotion {
  std::vector<PlannedSample> samples;  // t increasing
  double duration() const { return samples.empty() ? 0 : samples.back().t - samples.front().t; }
};

// TRAJ.csv: t, com_x, com_y, zmp_x, zmp_y, waist_theta, q0..q11 required; the waist at
// (waist_x, waist_y, waist_z) when those columns are present, otherwise where the sampling of
// the pattern generator puts it (wpg::waist_pose: at the CoM, at the gait's waist height);
// pitch and roll zero, yaw waist_theta. InputError naming the file, line and column.
PlannedMotion read_planned_motion(const std::filesystem::path& path, const robot::Robot& robot);

// The samples of the pattern generator (wpg::sample), the waist where the sampling puts it; with
// `frame`, moved from the walk's frame into the scene's (frame: the walk's frame in the scene, as
// the start footprint of a plan).
PlannedMotion planned_motion(const robot::Robot& robot, const std::vector<wpg::Sample>& samples,
                             const robot::Pose& frame = {});

// Standing still: the posture of `at` held for `duration` seconds, sampled at `dt`.
PlannedMotion standing_motion(const PlannedSample& at, double duration, double dt);

}  // namespace footlab::planners::simulation
