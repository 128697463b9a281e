#pragma once
// Files of the walking pattern generator (docs/formats-wpg.md): STEPS.json in, TRAJ.csv and
// TRAJ.json out.
#include <filesystem>
#include <vector>

#include "planners/wpg/sampling.hpp"
#include "planners/wpg/smoothing.hpp"
#include "support/csv.hpp"
#include "support/json.hpp"

namespace footlab::planners::wpg {

struct StepsFile {
  Side first_support = Side::left;
  std::vector<Placement> steps;  // yaw in radians (the file has degrees)
  // Empty, or the via-point height of each step's swing (m), and then, when the file gives
  // "final_swing_height", the last rise's (make_walk's swing_heights).
  std::vector<double> swing_heights;
};
StepsFile read_steps_file(const std::filesystem::path& path);
StepsFile steps_from_json(const support::JsonField& root);  // errors name root's JSON path

// The CSV columns, in order: t, com_x, com_y, com_z, zmp_x, zmp_y, lf_x, lf_y, lf_z, lf_theta,
// rf_x, rf_y, rf_z, rf_theta, waist_x, waist_y, waist_z, waist_theta, q0 ... q11. The waist
// (the floating base) is the pose the IK placed it at (waist_pose), so that the legs are
// replayed by forward kinematics from the row alone.
std::vector<std::string> trajectory_columns();
// One CSV row. `frame`: the pose, in the file's frame, of the frame the sample is in (a walk
// started on a scene's start footprint is in that footprint's frame; its file is in the scene's).
std::vector<support::CsvTable::Cell> trajectory_row(const robot::Robot& robot, const Sample& sample,
                                                    const Placement& frame = {});
void write_trajectory_csv(const std::filesystem::path& path, const robot::Robot& robot,
                          const std::vector<Sample>& samples, const Placement& frame = {});
// TRAJ.json: z_c, g, T, t1, t2, the overlaps, durations, and the input.
support::Json trajectory_json(const robot::Robot& robot, const StepsFile& steps, const Sequence& seq,
                              bool smoothed, std::size_t samples, bool all_reachable);

}  // namespace footlab::planners::wpg
