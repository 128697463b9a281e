#pragma once
// A motion to look at: per sample its time, the waist pose, the 12 joint angles, the CoM and the
// ZMP, read from TRAJ.csv or taken from wpg samples. The link frames come from the forward
// kinematics of the collision checks (robot::body_frames, then scene::to_world for a motion in
// the frame of the start's support foot), so that what the viewer shows is what was checked.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "planners/robot/body.hpp"
#include "planners/scene/scene.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::view {

using robot::Side;

struct Motion {
  std::vector<double> t;
  std::vector<robot::Pose> waist;  // in the motion's frame
  std::vector<robot::JointVector> q;
  std::vector<Eigen::Vector3d> com;
  std::vector<Eigen::Vector2d> zmp;
  // Both feet (x, y, z, yaw) at the first sample, [Side]: where the walk starts.
  std::array<Eigen::Vector4d, 2> first_feet{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
  // Set: the motion is in the frame of a walk started on this footprint at the origin
  // (wpg::make_walk), moved into the world by scene::to_world. Unset: already in the world.
  std::optional<scene::Footprint> start;

  std::size_t size() const { return t.size(); }
  // The world frames of the 7 links at sample i.
  robot::BodyFrames frames(const robot::Robot& robot, std::size_t i) const;
  Eigen::Vector3d world_point(const Eigen::Vector3d& p) const;  // a point of the motion's frame
};

// The samples of a walk (the waist as the sampling puts it: wpg::waist_pose).
Motion motion_of(const robot::Robot& robot, const std::vector<wpg::Sample>& samples,
                 std::optional<scene::Footprint> start = std::nullopt);

// The samples at least `dt` apart from the previous one kept, and the last one (a lighter glTF for
// reports: 20 ms is 50 frames a second).
Motion thinned(const Motion& motion, double dt);

// TRAJ.csv (docs/formats-wpg.md) or RUN.csv: the columns by name, extra columns ignored. The
// waist is (waist_x, waist_y, waist_z, waist_theta) when the file has the first three, otherwise
// wpg::waist_pose of the row's CoM and waist_theta. InputError naming the file and line.
Motion read_trajectory_csv(const robot::Robot& robot, const std::filesystem::path& path);

// Puts a motion read from a file on the scene's start footprint `start`: a motion whose first
// sample has the start's support foot on `start` is in the scene's frame already; one whose
// first sample has it at the origin with yaw 0 is in the frame of the start's support foot
// (`footlab plan discrete --traj`, `footlab replan`) and is moved by scene::to_world. Anything
// else is an InputError naming `where` (the motion and the plan or scene disagree).
void place_on_start(Motion& motion, const scene::Footprint& start, const std::string& where);

}  // namespace footlab::planners::view
